#pragma once
// The HUD question on a rendered driver's view (the paper's section 3): is the symbol clearly
// seen, and is the bright spot — the LCD's black level seen through the optics — noticed?
//  - the symbol against its surround, the spot: CR = Lt / Lb, both measured;
//  - the spot against the world around it: its increment over the world behind it is the
//    backlight leaking through the black pixels, a_spot * L_LED (a from the optics), seen
//    against the measured background ring: CR = (Lb + a_spot L_LED) / Lb;
// with a veiling luminance (from glare) added to target and background, and the visibility
// level VL = (Lt - Lb) / dL_th of Adrian's model (analysis/visibility.h) for the whole
// symbol's and the whole spot's visual size.
// Because the HUD's light is linear in the LED luminance and the world's is not affected by it,
// each region's luminance is L = a * L_LED + b with a from the optics (chain factor x picture)
// and b the rest; that gives the LED luminance range in which the symbol passes and the spot
// stays unnoticed, for every condition, from one render.
#include <optional>
#include <vector>

#include "imphoton/hud/hud_regions.h"

namespace imphoton::hud {

struct Observer {
    double ageYears = 23, exposureS = 2, k = 1;
};

struct Criteria {
    double symbolMinContrastRatio = 1.5;  ///< "just visible" for projected symbols (TI DLPA116)
    double symbolMinVl = 7;               ///< comfortable for night driving (Adrian 1989)
    double spotMaxVl = 1;                 ///< VL 1 = 50 % detection threshold (k = 1)
};

struct RegionLuminance {
    double mean = 0, standardError = 0;
    int pixels = 0;
};

struct HudMetrics {
    RegionLuminance symbol, spot, background;
    double veilingCdM2 = 0;
    std::optional<double> symbolContrastRatio, spotContrastRatio;  ///< none: background 0
    double symbolVl = 0, spotVl = 0;
    bool symbolPasses = false, spotNoticed = false;
    /// LED luminance per region that the optics bring to the eye (cd/m² per cd/m²).
    double symbolPerLed = 0, spotPerLed = 0;
    /// LED luminances (cd/m²) where the symbol passes / the spot starts to be noticed; none if
    /// never within 1e-3 .. 1e7 cd/m².
    std::optional<double> ledMinForSymbol, ledMaxForSpot;
};

/// Y and its per-pixel standard error (cd/m²) of the render, the regions, the LED luminance
/// it was rendered with and the veiling luminance.
HudMetrics measureHud(const std::vector<float>& Y, const std::vector<float>& stderrY,
                      const HudRegions& regions, const HudParams& params, double veilingCdM2,
                      const Observer& observer, const Criteria& criteria);

}  // namespace imphoton::hud
