#include "imphoton/analysis/contrast.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "imphoton/core/error.h"

namespace imphoton::analysis {

ContrastResult analyseContrast(const ContrastInput& in) {
    const size_t n = static_cast<size_t>(in.width) * in.height;
    if (n == 0 || in.Y.size() != n) throw InputError("contrast: empty image");
    if (in.target.size() != n)
        throw InputError("contrast: the target mask's size differs from the image's");
    if (in.background.size() != n)
        throw InputError("contrast: the background mask's size differs from the image's");
    if (!(in.pixelSolidAngleSr > 0))
        throw InputError("contrast: the pixel solid angle must be > 0");
    ContrastResult r;
    double st = 0, sb = 0;
    for (size_t i = 0; i < n; ++i) {
        const bool t = in.target[i] != 0, b = in.background[i] != 0;
        if (!t && !b) continue;
        const double y = in.Y[i];
        if (!std::isfinite(y) || y < 0)
            throw InputError("contrast: pixel (" + std::to_string(i % in.width) + ", " +
                             std::to_string(i / in.width) +
                             ") has a negative or non-finite luminance");
        if (t && b) throw InputError("contrast: the target and background masks overlap");
        if (t) st += y, ++r.targetPixels;
        if (b) sb += y, ++r.backgroundPixels;
    }
    if (r.targetPixels == 0) throw InputError("contrast: the target mask is empty");
    if (r.backgroundPixels == 0) throw InputError("contrast: the background mask is empty");
    r.targetCdM2 = st / r.targetPixels + in.veilingCdM2;
    r.backgroundCdM2 = sb / r.backgroundPixels + in.veilingCdM2;
    if (!(r.backgroundCdM2 > 0)) throw InputError("contrast: the background is black (0 cd/m²)");
    const double lmax = std::max(r.targetCdM2, r.backgroundCdM2),
                 lmin = std::min(r.targetCdM2, r.backgroundCdM2);
    r.weber = (r.targetCdM2 - r.backgroundCdM2) / r.backgroundCdM2;
    r.michelson = (lmax - lmin) / (lmax + lmin);
    r.ratio = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
    // Angular size: the diameter of a disk of the target's solid angle.
    const double omega = r.targetPixels * in.pixelSolidAngleSr;
    r.targetArcmin = 2.0 * std::sqrt(omega / std::numbers::pi) * (180.0 / std::numbers::pi) * 60.0;
    VisibilityParams vp;
    vp.targetArcmin = r.targetArcmin;
    vp.backgroundCdM2 = r.backgroundCdM2;
    vp.ageYears = in.ageYears;
    vp.exposureS = in.exposureS;
    vp.k = in.k;
    vp.negativeContrast = r.targetCdM2 < r.backgroundCdM2;
    r.thresholdDeltaLCdM2 = thresholdDeltaL(vp);
    r.visibilityLevel = std::fabs(r.targetCdM2 - r.backgroundCdM2) / r.thresholdDeltaLCdM2;
    r.visible = r.visibilityLevel >= in.requiredVl;
    return r;
}

}  // namespace imphoton::analysis
