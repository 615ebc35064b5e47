#pragma once
// False-colour rendering of a luminance image with a labelled legend in cd/m² (OpenCV's
// "turbo" colour map), optionally outlining glare sources; or of any map of values, with
// its unit and axes.
#include <optional>
#include <string>
#include <vector>

#include "imphoton/analysis/glare.h"
#include "imphoton/core/image.h"

namespace imphoton::analysis {

/// Axes around the picture (a map rather than an image): the value range each edge stands
/// for, tick spacing, labels and a title.
struct PlotAxes {
    double xMin = 0, xMax = 1, yMin = 0, yMax = 1;  ///< left/right and bottom/top edges
    double xTick = 0.25, yTick = 0.25;
    std::string xLabel, yLabel, title;
};

struct FalseColorOptions {
    bool logScale = true;
    double minCdM2 = 0;                  ///< 0: automatic (log: max / 10^4; linear: 0)
    double maxCdM2 = 0;                  ///< 0: automatic (the 99.5th percentile)
    const GlareResult* glare = nullptr;  ///< outline the threshold contour of its sources
    std::string unit = "cd/m2";          ///< under the legend (ASCII: the font has no superscripts)
    std::optional<PlotAxes> axes;        ///< ticks and labels around the picture
};

/// The false-colour picture with its legend (io/png.h writes it). Throws InputError for an
/// empty image or a bad scale.
ImageRgb8 falseColorImage(const LuminanceImage& img, const FalseColorOptions& opt);

}  // namespace imphoton::analysis
