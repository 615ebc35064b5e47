#pragma once
// Contrast of a target against its background in a luminance image, for the HUD question
// "is the symbol clearly seen, is the bright spot noticeable":
// Weber C = (Lt - Lb) / Lb, Michelson M = (Lmax - Lmin) / (Lmax + Lmin), ratio Lmax / Lmin,
// with a veiling luminance (disability glare) added to both target and background, and the
// visibility level VL = |Lt - Lb| / dL_th of Adrian's model.
#include <cstdint>
#include <vector>

#include "imphoton/analysis/visibility.h"

namespace imphoton::analysis {

struct ContrastInput {
    int width = 0, height = 0;
    std::vector<float> Y;                     ///< cd/m²
    std::vector<uint8_t> target, background;  ///< masks, non-zero = in the region
    double pixelSolidAngleSr = 0;             ///< for the target's angular size
    double veilingCdM2 = 0;
    double ageYears = 23, exposureS = 2, k = 1;
    double requiredVl = 1;  ///< "visible" when VL >= this
};

struct ContrastResult {
    double targetCdM2 = 0, backgroundCdM2 = 0;
    double weber = 0, michelson = 0, ratio = 0;
    double targetArcmin = 0;
    double thresholdDeltaLCdM2 = 0, visibilityLevel = 0;
    bool visible = false;
    int targetPixels = 0, backgroundPixels = 0;
};

/// Throws InputError for mismatched sizes, empty masks, overlapping masks or bad pixels.
ContrastResult analyseContrast(const ContrastInput& in);

}  // namespace imphoton::analysis
