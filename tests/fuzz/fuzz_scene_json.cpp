// libFuzzer target: the scene-file parser and the scene build on arbitrary bytes. Every input
// must end in a scene or an InputError — never a crash, a sanitizer report or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/scene/scene.h"
#include "imphoton/scenefile/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace imphoton;
    const std::string text(reinterpret_cast<const char*>(data), size);
    // Mesh files are not read: every "mesh" is one triangle (the parser's checks still run).
    const scenefile::MeshLoader loader = [](const std::string&) {
        MeshD m;
        m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        m.triangles = {{0, 1, 2}};
        return m;
    };
    try {
        const scenefile::SceneFile sf =
            scenefile::parseScene(text, "fuzz.json", "/nonexistent-imphoton-fuzz", loader);
        SceneBuildReport report;
        Scene::build(sf.scene, &report);
    } catch (const InputError&) {
    }
    return 0;
}
