#pragma once
// From files to the analysis library's plain inputs: an EXR with its header and PNG masks.
#include <string>
#include <vector>

#include "imphoton/analysis/contrast.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/png.h"

namespace imphoton::io {

/// Angular size (rad) of a pixel at the image centre, from the projection and vertical (or
/// fisheye) field of view: the flags when given (non-empty, > 0), else the EXR header.
/// Throws InputError naming the image when neither says.
double centralPixelAngle(const ExrLuminance& e, const std::string& image, std::string projection,
                         double fovDeg);

/// Image and masks as a ContrastInput (masks must have the image's size).
analysis::ContrastInput contrastInput(const ExrLuminance& e, const Mask& target,
                                      const Mask& background, double pixelAngle);

}  // namespace imphoton::io
