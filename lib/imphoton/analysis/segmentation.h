#pragma once
// Automatic target/background segmentation for contrast measurements (OpenCV): the target is
// the bright class of Otsu's threshold on log luminance (optionally within a region), cleaned
// by a morphological opening; the background is a ring of `ringPx` pixels around it.
#include <cstdint>
#include <vector>

#include "imphoton/analysis/glare.h"

namespace imphoton::analysis {

struct Segmentation {
    std::vector<uint8_t> target, background;
    double thresholdCdM2 = 0;
};

/// Throws InputError when nothing separates (a uniform image) or the region is empty.
Segmentation segmentTarget(const LuminanceImage& img, int ringPx = 3,
                           const std::vector<uint8_t>* region = nullptr);

}  // namespace imphoton::analysis
