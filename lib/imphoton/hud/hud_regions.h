#pragma once
// Where the symbol, the bright spot (the LCD's black area seen through the optics) and the
// world around it are in the driver's view, found by tracing the HUD's specular chain from the
// eye deterministically through the built scene (no noise): each pixel is sampled sub x sub
// times; the masks keep only pixels wholly inside a region, shrunk so that the windshield's
// ghost image (about one pixel) does not mix the regions. Also checks the built optics: the
// beam from every eyebox position reaches the LCD over the whole field of view, and no mirror
// or LCD edge passes through another optical part.
#include <cstdint>
#include <string>
#include <vector>

#include "imphoton/hud/hud_build.h"
#include "imphoton/scene/scene.h"

namespace imphoton::hud {

struct HudRegions {
    int width = 0, height = 0;
    std::vector<uint8_t> symbol, spot, background;
    /// Mean chain factor (hud_optics.h chainFactor) over each pixel's sub-samples, for pixels
    /// that see the LCD; 0 elsewhere.
    std::vector<float> chainFactor;
    int symbolPixels = 0, spotPixels = 0, backgroundPixels = 0;
    /// Visual size of the whole symbol and the whole spot (all pixels touching them), arcmin.
    double symbolArcmin = 0, spotArcmin = 0;
};

HudRegions traceRegions(const Scene& scene, const HudBuild& hud, int sub = 4);

/// Throws InputError("LABEL: hud.optics: ...") when the built optics do not work as designed;
/// `label` names the scene's source (its file).
void verifyHud(const Scene& scene, const HudBuild& hud, const std::string& label);

}  // namespace imphoton::hud
