#pragma once
// The scene file (README.md, "Scene file"): strict JSON. Every key is checked; unknown keys,
// wrong types and invalid values are InputErrors of the form "FILE: key.path: what is wrong".
// The reader fills a SceneBuilder (scene_builder.h) block by block; the builder makes the
// physics (the environment's sun and sky, the HUD's optics).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "imphoton/scenefile/scene_builder.h"

namespace imphoton::scenefile {

/// Reads a mesh file into arrays; throws InputError (message without the file prefix is
/// fine: the caller adds the key path). Supplied by the VTK layer; may be empty.
using MeshLoader = std::function<MeshD(const std::string& path)>;

/// What to read of a scene file's text into a builder.
struct ReadOptions {
    /// Only what the image size needs: the camera or the HUD block (nothing is read from
    /// disk, no sky is made; the other blocks are skipped unchecked).
    bool sizeOnly = false;
    /// Replaces the file's "environment" block (the VTK sun filter's environment).
    std::optional<sky::EnvironmentDesc> environment;
    /// A file without "camera" (and without "hud") is fine: the caller sets the camera.
    bool cameraOptional = false;
};

/// Reads a scene file's text into `b` (which the caller may add to, then finishes). Relative
/// paths (meshes, textures, envmaps) resolve against `baseDir`; messages start with b.label().
void readScene(const std::string& text, const std::string& baseDir, const MeshLoader& meshLoader,
               SceneBuilder& b, const ReadOptions& options = {});

/// Reads and validates a scene file. Relative paths inside it (meshes, textures, envmaps)
/// are resolved against the file's folder.
SceneFile loadSceneFile(const std::string& path, const MeshLoader& meshLoader);
/// The same from text; `label` names the source in messages, `baseDir` resolves paths.
/// With `requireContent` false a scene without objects and lights is accepted (the VTK
/// renderer adds its input geometry afterwards and checks then).
SceneFile parseScene(const std::string& text, const std::string& label, const std::string& baseDir,
                     const MeshLoader& meshLoader, bool requireContent = true);

/// Named materials outside a scene file (the VTK renderer's MaterialsJson): an object of
/// named materials, as a scene file's "materials", or an array of materials with a "name"
/// each (then `byPosition` is true: numeric material ids index the array). Messages about the
/// text's form start with `who`, those about a material's keys with `label`.
struct MaterialList {
    std::vector<Material> materials;
    bool byPosition = false;
};
MaterialList readMaterialList(const std::string& text, const std::string& who,
                              const std::string& label, const std::string& baseDir);

}  // namespace imphoton::scenefile
