#pragma once
// The scene file (README.md, "Scene file"): strict JSON. Every key is checked; unknown keys,
// wrong types and invalid values are InputErrors of the form "FILE: key.path: what is wrong".
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "imphoton/hud/hud_build.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/description.h"

namespace imphoton::scenefile {

/// Reads a mesh file into arrays; throws InputError (message without the file prefix is
/// fine: the caller adds the key path). Supplied by the VTK layer; may be empty.
using MeshLoader = std::function<MeshD(const std::string& path)>;

struct SceneFile {
    SceneDescription scene;
    RenderSettings render;
    std::vector<std::string> warnings;
    /// What the "environment" block produced (sun position, sky type, illuminances), or empty.
    std::string environmentSummary;
    /// The head-up display built from a "hud" block (its optics, materials and picture).
    std::optional<hud::HudBuild> hud;
};

/// Reads and validates a scene file. Relative paths inside it (meshes, textures, envmaps)
/// are resolved against the file's folder.
SceneFile loadSceneFile(const std::string& path, const MeshLoader& meshLoader);
/// The same from text; `label` names the source in messages, `baseDir` resolves paths.
/// With `requireContent` false a scene without objects and lights is accepted (the VTK
/// renderer adds its input geometry afterwards and checks then).
SceneFile parseScene(const std::string& text, const std::string& label, const std::string& baseDir,
                     const MeshLoader& meshLoader, bool requireContent = true);

}  // namespace imphoton::scenefile
