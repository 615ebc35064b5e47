#pragma once
// False-colour rendering of a luminance image with a labelled legend in cd/m² (OpenCV's
// "turbo" colour map), optionally outlining glare sources.
#include <string>
#include <vector>

#include "imphoton/analysis/glare.h"
#include "imphoton/core/image.h"

namespace imphoton::analysis {

struct FalseColorOptions {
    bool logScale = true;
    double minCdM2 = 0;                  ///< 0: automatic (log: max / 10^4; linear: 0)
    double maxCdM2 = 0;                  ///< 0: automatic (the 99.5th percentile)
    const GlareResult* glare = nullptr;  ///< outline the threshold contour of its sources
};

/// The false-colour picture with its legend (io/png.h writes it). Throws InputError for an
/// empty image or a bad scale.
ImageRgb8 falseColorImage(const LuminanceImage& img, const FalseColorOptions& opt);

}  // namespace imphoton::analysis
