// The scene file parser: every bad input gets a message naming the file, the key path and
// what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/render/method_registry.h"
#include "imphoton/scene/scene.h"
#include "imphoton/scenefile/scene_file.h"

using namespace imphoton;

namespace {

const std::string kCamera = R"("camera": {"position": [0, -3, 1], "look_at": [0, 0, 0]})";

std::string messageOf(const std::string& text, const scenefile::MeshLoader& loader = {}) {
    try {
        scenefile::parseScene(text, "scene.json", "/scenes", loader);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string withBody(const std::string& body) {
    return "{" + kCamera + ", " + body + "}";
}

const std::string kLight =
    R"("lights": [{"type": "point", "position": [0, 0, 3], "intensity": 100}])";

}  // namespace

TEST(SceneFile, ParsesTheDesignExampleSubset) {
    const auto sf = scenefile::parseScene(withBody(R"(
        "materials": {"white": {"type": "diffuse", "reflectance": 0.8},
                      "glass": {"type": "dielectric", "ior": 1.52},
                      "combiner": {"type": "coated", "reflectance": 0.25, "transmittance": 0.70},
                      "lamp": {"type": "emitter", "luminance": [1000, 900, 800], "two_sided": true}},
        "objects": [{"shape": "sphere", "center": [0, 0, 0.5], "radius": 0.5, "material": "glass"},
                    {"shape": "rectangle", "corner": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0], "material": "lamp"},
                    {"shape": "box", "center": [0, 0, 0], "size": [1, 2, 3], "rotation_z_deg": 15, "material": "white"},
                    {"shape": "disk", "center": [0, 0, 2], "normal": [0, 0, -1], "radius": 0.2, "material": "combiner"}],
        "lights": [{"type": "point", "position": [0, 0, 2], "intensity": 100},
                   {"type": "sun", "direction": [0.3, 0.2, 0.9], "illuminance": 100000},
                   {"type": "sky", "model": "uniform", "luminance": 5000}],
        "render": {"method": "auto", "time": 60, "target_error": 0.02, "seed": 1})"),
                                          "scene.json", ".", {});
    EXPECT_EQ(sf.scene.materials.size(), 4u);
    EXPECT_EQ(sf.scene.objects.size(), 4u);
    EXPECT_EQ(sf.scene.objects[2].mesh.triangles.size(), 12u);
    EXPECT_EQ(sf.scene.lights.size(), 3u);
    EXPECT_EQ(sf.render.timeS, 60);
    EXPECT_EQ(sf.render.targetError, 0.02);
    const auto lamp = std::find_if(sf.scene.materials.begin(), sf.scene.materials.end(),
                                   [](const Material& m) { return m.name == "lamp"; });
    ASSERT_NE(lamp, sf.scene.materials.end());
    EXPECT_EQ(lamp->luminance.r, 1000.f);
    EXPECT_TRUE(lamp->twoSided);
}

TEST(SceneFile, UnknownKeyNamesItsPath) {
    EXPECT_EQ(messageOf(withBody(
                  R"("materials": {"glass": {"type": "dielectric", "iorr": 1.5}}, )" + kLight)),
              "scene.json: materials.glass.iorr: unknown key");
    EXPECT_EQ(messageOf(withBody(R"("light": [], )" + kLight)), "scene.json: light: unknown key");
}

TEST(SceneFile, UnknownMaterial) {
    EXPECT_EQ(
        messageOf(withBody(
            R"("objects": [{"shape": "sphere", "center": [0,0,0], "radius": 1, "material": "steel"}])")),
        "scene.json: objects[0].material: unknown material 'steel'");
}

TEST(SceneFile, UnknownMaterialType) {
    EXPECT_EQ(
        messageOf(withBody(R"("materials": {"m": {"type": "velvet"}}, )" + kLight)),
        "scene.json: materials.m.type: unknown material type 'velvet' (expected diffuse, mirror, "
        "dielectric, coated, glossy, emitter, absorber or polarizer)");
}

TEST(SceneFile, NaNAndInfiniteCoordinates) {
    // JSON has no NaN literal: the parser reports where the file stops being JSON.
    const std::string nan = messageOf(withBody(
        R"("materials": {"w": {"type": "diffuse", "reflectance": 0.5}}, "objects": [{"shape": "sphere", "center": [NaN, 0, 0], "radius": 1, "material": "w"}])"));
    EXPECT_EQ(nan.rfind("scene.json: invalid JSON: parse error at line 1, column ", 0), 0u) << nan;
    // An overflowing number is refused by the parser too.
    EXPECT_EQ(
        messageOf(withBody(
            R"("materials": {"w": {"type": "diffuse", "reflectance": 0.5}}, "objects": [{"shape": "sphere", "center": [1e999, 0, 0], "radius": 1, "material": "w"}])")),
        "scene.json: invalid JSON: number overflow parsing '1e999'");
}

TEST(SceneFile, NegativeLuminanceAndOutOfRangeValues) {
    EXPECT_EQ(messageOf(withBody(
                  R"("materials": {"screen": {"type": "emitter", "luminance": [100, -1, 100]}}, )" +
                  kLight)),
              "scene.json: materials.screen.luminance: must not be negative");
    EXPECT_EQ(messageOf(withBody(
                  R"("materials": {"w": {"type": "diffuse", "reflectance": 1.2}}, )" + kLight)),
              "scene.json: materials.w.reflectance: must be <= 1");
    EXPECT_EQ(messageOf(withBody(R"("materials": {"glass": {"type": "dielectric", "ior": 0.9}}, )" +
                                 kLight)),
              "scene.json: materials.glass.ior: must be > 1");
    EXPECT_EQ(
        messageOf(withBody(
            R"("materials": {"c": {"type": "coated", "reflectance": 0.5, "transmittance": 0.6}}, )" +
            kLight)),
        "scene.json: materials.c: reflectance + transmittance must not exceed 1");
    EXPECT_EQ(messageOf(withBody(
                  R"("materials": {"w": {"type": "diffuse", "reflectance": "white"}}, )" + kLight)),
              "scene.json: materials.w.reflectance: must be a number or an array [r, g, b]");
    EXPECT_EQ(messageOf(withBody(
                  R"("lights": [{"type": "point", "position": [0, 0, 3], "intensity": -5}])")),
              "scene.json: lights[0].intensity: must not be negative");
}

// An image imphoton cannot hold is refused before anything is allocated, with its numbers.
TEST(SceneFile, ImagesTooLargeForImphotonOrTheMachine) {
    auto messageOfFit = [](int w, int h, double memory) {
        try {
            checkImageFits(w, h, memory);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(messageOfFit(100000, 100000, 0),
              "camera: an image of 100000 x 100000 pixels (10000000000) would need at least 890 GB "
              "(89 bytes per pixel): more than the 268435456 pixels (2^28) imphoton renders");
    EXPECT_EQ(
        messageOfFit(16000, 10000, 16e9),
        "camera: an image of 16000 x 10000 pixels (160000000) would need at least 14.2 GB (89 "
        "bytes per pixel), more than 80 % of this machine's 16 GB of memory");
    EXPECT_EQ(messageOfFit(16000, 10000, 32e9), "no error");
    EXPECT_EQ(messageOfFit(16000, 10000, 0), "no error");  // memory unknown: the 2^28 cap only
}

TEST(SceneFile, ZeroSizeImages) {
    EXPECT_EQ(messageOf(R"({"camera": {"position": [0,-3,1], "look_at": [0,0,0], "width": 0}, )" +
                        kLight + "}"),
              "scene.json: camera.width: must be a positive integer");
    EXPECT_EQ(messageOf(R"({"camera": {"position": [0,-3,1], "look_at": [0,0,0], "height": -4}, )" +
                        kLight + "}"),
              "scene.json: camera.height: must be a positive integer");
    EXPECT_EQ(
        messageOf(R"({"camera": {"position": [0,-3,1], "look_at": [0,-3,1]}, )" + kLight + "}"),
        "scene.json: camera.look_at: must differ from position");
}

TEST(SceneFile, EmptySceneAndMissingCamera) {
    EXPECT_EQ(messageOf("{" + kCamera + "}"),
              "scene.json: scene is empty: no objects and no lights");
    EXPECT_EQ(messageOf(R"({"objects": []})"), "scene.json: missing required key 'camera'");
    EXPECT_EQ(messageOf("[]"), "scene.json: must be an object, got array");
}

TEST(SceneFile, MissingFiles) {
    const scenefile::MeshLoader loader = [](const std::string&) -> MeshD {
        throw InputError("unreachable");
    };
    EXPECT_EQ(
        messageOf(
            withBody(
                R"("materials": {"w": {"type": "diffuse", "reflectance": 0.5}}, "objects": [{"mesh": "room.obj", "material": "w"}])"),
            loader),
        "scene.json: objects[0].mesh: file not found: /scenes/room.obj");
    EXPECT_EQ(
        messageOf(withBody(
            R"("materials": {"s": {"type": "emitter", "luminance": 100, "texture": "symbols.png"}}, )" +
            kLight)),
        "scene.json: materials.s.texture: /scenes/symbols.png: file not found");
    EXPECT_EQ(messageOf(withBody(R"("lights": [{"type": "envmap", "file": "sky.exr"}])")),
              "scene.json: lights[0].file: /scenes/sky.exr: file not found");
}

TEST(SceneFile, ShapeAndObjectErrors) {
    const std::string w = R"("materials": {"w": {"type": "diffuse", "reflectance": 0.5}}, )";
    EXPECT_EQ(messageOf(withBody(w + R"("objects": [{"shape": "torus", "material": "w"}])")),
              "scene.json: objects[0].shape: unknown shape 'torus' (expected sphere, rectangle, "
              "quad, box or disk)");
    EXPECT_EQ(
        messageOf(withBody(
            w +
            R"("objects": [{"shape": "sphere", "center": [0,0,0], "radius": 0, "material": "w"}])")),
        "scene.json: objects[0].radius: must be > 0");
    EXPECT_EQ(messageOf(withBody(w + R"("objects": [{"material": "w"}])")),
              "scene.json: objects[0]: needs exactly one of 'mesh' (a file) or 'shape'");
    EXPECT_EQ(
        messageOf(withBody(
            w +
            R"("objects": [{"shape": "sphere", "center": [0,0], "radius": 1, "material": "w"}])")),
        "scene.json: objects[0].center: must be an array of 3 numbers");
}

TEST(SceneFile, RenderBlockAndEnvironment) {
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"method": "magic"})")),
              "scene.json: render.method: unknown method 'magic' (expected auto, pt, pm or cpim)");
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"time": -1})")),
              "scene.json: render.time: must be >= 0 seconds");
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"spp": 1.5})")),
              "scene.json: render.spp: must be an integer, got number");
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"filter_radius_factor": -1})")),
              "scene.json: render.filter_radius_factor: must be >= 0 (0: no filtering)");
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"filter_radius_factor": 0})")),
              "(no error)");
}

TEST(SceneFile, EverySettingAMethodDeclaresIsARenderKey) {
    // The registry's list of what each method reads names keys of the "render" block (a
    // value may be out of range, the key is known).
    auto message = [](std::string_view method, std::string_view key) {
        return messageOf(withBody(kLight + R"(, "render": {"method": ")" + std::string(method) +
                                  R"(", ")" + std::string(key) + R"(": 2})"));
    };
    EXPECT_EQ(message("pm", "bogus"), "scene.json: render.bogus: unknown key");
    for (const Method* m : methods())
        for (std::string_view key : m->settings)
            EXPECT_EQ(message(m->name, key).find("unknown key"), std::string::npos)
                << m->name << ": " << key;
}

TEST(SceneFile, TheCommittedScenesParse) {
    for (const char* name : {"cornell.json", "analytic/point_plane.json", "analytic/sky_plane.json",
                             "analytic/furnace_099.json", "analytic/tiny_optic.json"}) {
        const std::string path = std::string(IMPHOTON_DATA_DIR) + "/scenes/" + name;
        EXPECT_NO_THROW(scenefile::loadSceneFile(path, {})) << path;
    }
}

TEST(SceneFile, UnreadableFile) {
    try {
        scenefile::loadSceneFile("/nonexistent/scene.json", {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/scene.json: cannot open the scene file");
    }
}

TEST(SceneFile, LuminaireFromAPhotometricFile) {
    const std::string dir = std::string(IMPHOTON_TESTS_DIR) + "/photometry";
    const auto scene = [&](const std::string& light) {
        return scenefile::parseScene(withBody(R"("lights": [)" + light + "]"), "scene.json", dir,
                                     {});
    };
    // Tilted by 45 degrees (aim and up turned about y): the file's TILT=INCLUDE data give
    // 0.9 of the flux there.
    const scenefile::SceneFile sf = scene(
        R"({"type": "luminaire", "file": "asymmetric_c.ies", "position": [0, 0, 3],
            "aim": [1, 0, -1], "up": [1, 0, 1], "multiplier": 2})");
    ASSERT_EQ(sf.luminaires.size(), 1u);
    EXPECT_EQ(sf.luminaires[0].rfind("lights[0]: " + dir +
                                         "/asymmetric_c.ies: IES LM-63-2019, "
                                         "type C, 25 x 37 angles, 1568.8",
                                     0),
              0u)
        << sf.luminaires[0];
    EXPECT_NE(sf.luminaires[0].find("; [MANUFAC] imphoton test luminaires"), std::string::npos);
    const auto built = Scene::build(sf.scene);
    const double flux = sf.scene.lights[0].luminaire->flux();
    EXPECT_NEAR(lightPower(built->lights()[0], 1), 2 * 0.9 * flux, 1e-3 * flux);
    // Upright, the factor at 0 degrees (1.0).
    const auto upright = Scene::build(
        scene(R"({"type": "luminaire", "file": "asymmetric_c.ies", "position": [0, 0, 3]})").scene);
    EXPECT_NEAR(lightPower(upright->lights()[0], 1), flux, 1e-3 * flux);

    EXPECT_EQ(messageOf(withBody(R"("lights": [{"type": "luminaire", "file": "lamp.ies",
                                    "position": [0, 0, 3]}])")),
              "scene.json: lights[0].file: /scenes/lamp.ies: cannot open the photometric file");
    const auto message = [&](const std::string& light) {
        try {
            scene(light);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(message(R"({"type": "luminaire", "file": "downlight_lambert.ies",
                          "position": [0, 0, 3], "aim": [0, 0, 2]})"),
              "scene.json: lights[0].up: must not be parallel to aim");
    EXPECT_EQ(message(R"({"type": "luminaire", "file": "downlight_lambert.ies",
                          "position": [0, 0, 3], "tilt": 10})"),
              "scene.json: lights[0].tilt: unknown key");
    EXPECT_EQ(message(R"({"type": "luminaire", "file": "downlight_lambert.ies",
                          "position": [0, 0, 3], "multiplier": -1})"),
              "scene.json: lights[0].multiplier: must not be negative");
}

TEST(SceneFile, GuideLightPathsIsTrueFalseOrAuto) {
    auto guide = [](const std::string& value) {
        return scenefile::parseScene(
                   withBody(kLight + R"(, "render": {"guide_light_paths": )" + value + "}"),
                   "scene.json", "/scenes", {})
            .render.photon.guideLightPaths;
    };
    EXPECT_EQ(guide("true"), LightGuide::On);
    EXPECT_EQ(guide("false"), LightGuide::Off);
    EXPECT_EQ(guide(R"("auto")"), LightGuide::Auto);
    EXPECT_EQ(scenefile::parseScene(withBody(kLight), "scene.json", "/scenes", {})
                  .render.photon.guideLightPaths,
              LightGuide::Auto);
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"guide_light_paths": "on"})")),
              "scene.json: render.guide_light_paths: must be true, false or \"auto\", got 'on'");
    EXPECT_EQ(messageOf(withBody(kLight + R"(, "render": {"guide_light_paths": 1})")),
              "scene.json: render.guide_light_paths: must be true, false or \"auto\", got number");
}
