#pragma once
// What vtkImphotonRenderer renders: its properties, an optional scene file (or JSON text)
// for materials, lights, environment and camera, and its input geometry, assembled into one
// libimphoton scene through the scene builder that the scene-file reader fills too — so a
// VTK pipeline and the CLI read the same file the same way. Plain C++ (not wrapped).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "imphoton/render/render_overrides.h"
#include "imphoton/scenefile/scene_file.h"

class vtkDataObject;

namespace imphoton::vtkfilters {

struct RendererProperties {
    std::string sceneFile, sceneJson;
    std::string materialsJson;
    std::string materialArray = "Material";
    std::string defaultMaterial;
    /// The camera from properties or a vtkCamera; used unless the scene has its own (then
    /// only when `cameraOverridesScene`, i.e. a vtkCamera was given).
    CameraDesc camera;
    bool cameraOverridesScene = false;
    int width = 0, height = 0;                       ///< > 0: override the scene's image size
    std::vector<std::array<double, 4>> pointLights;  ///< x, y, z, intensity (cd)
    double skyLuminance = 0;                         ///< uniform sky, cd/m²; 0 = none
    /// The sun input's environment (second input); replaces the scene file's.
    std::optional<sky::EnvironmentDesc> environment;
    /// Render settings: negative / empty = the scene file's (or the renderer's defaults).
    RenderOverrides render;
};

struct AssembledScene {
    scenefile::SceneFile file;
    std::string label;  ///< how messages name the source
    size_t inputTriangles = 0;
};

/// Throws InputError with a message naming the property, the input block or the scene-file
/// key. `loadGeometry` false parses only what the image size needs (RequestInformation): the
/// camera or the HUD block; nothing is read from disk and the input is not converted.
AssembledScene assembleScene(const RendererProperties& p, vtkDataObject* input, bool loadGeometry);

}  // namespace imphoton::vtkfilters
