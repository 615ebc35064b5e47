#pragma once
// False-colour rendering of a luminance image with a labelled legend in cd/m² (OpenCV's
// "turbo" colour map), optionally outlining glare sources.
#include <string>
#include <vector>

#include "imphoton/analysis/glare.h"

namespace imphoton::analysis {

struct FalseColorOptions {
    bool logScale = true;
    double minCdM2 = 0;                  ///< 0: automatic (log: max / 10^4; linear: 0)
    double maxCdM2 = 0;                  ///< 0: automatic (the 99.5th percentile)
    const GlareResult* glare = nullptr;  ///< outline the threshold contour of its sources
};

/// Writes a PNG. Throws InputError for an empty image or a bad scale, std::runtime_error on I/O.
void writeFalseColorPng(const std::string& path, const LuminanceImage& img,
                        const FalseColorOptions& opt);
/// The same PNG as bytes (for embedding in a report).
std::vector<unsigned char> falseColorPng(const LuminanceImage& img, const FalseColorOptions& opt);

}  // namespace imphoton::analysis
