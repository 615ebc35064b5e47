#pragma once
// Turns HudParams into scene geometry: windshield, concave and fold mirrors, the LCD with its
// picture, the dashboard with the opening the beam passes, the housing below it, roof, doors,
// hood and seat back, and the driver's eye as the camera. Everything is generated from the
// parameters (no mesh files); the outside world is the scene file's own objects and lights.
#include <cstdint>
#include <memory>

#include "imphoton/hud/hud_optics.h"
#include "imphoton/scene/description.h"

namespace imphoton::hud {

struct HudBuild {
    HudParams params;
    HudOptics optics;
    /// Indices into SceneDescription::materials.
    uint32_t windshieldMaterial = 0, concaveMaterial = 0, foldMaterial = 0, pguMaterial = 0;
    /// The LCD picture as the driver sees it (texture before any left-right mirroring).
    std::shared_ptr<const ImageRgb> picture;
    /// Where the picture came from: the built-in name or the file.
    std::string pictureSource;
    /// The HUD's objects (the car and its optics) in SceneDescription::objects.
    size_t firstObject = 0, objectCount = 0;
};

/// Designs the optics (throws InputError "hud.<key>: ..."), appends the HUD's materials and
/// objects to `scene` and sets its camera to the eye. `picture` overrides the built-in
/// symbols (a loaded "pgu.image").
HudBuild buildHud(const HudParams& p, SceneDescription* scene,
                  std::shared_ptr<const ImageRgb> picture = nullptr);

}  // namespace imphoton::hud
