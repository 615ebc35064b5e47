#pragma once
// A plain linear-RGB raster, row-major from the top row; used for textures and environment
// maps, which io/ reads and hands to the library (the library itself never reads files).
#include <cstdint>
#include <vector>

#include "imphoton/core/rgb.h"

namespace imphoton {

struct ImageRgb {
    int width = 0, height = 0;
    std::vector<Rgb> pixels;
    const Rgb& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
    bool empty() const { return pixels.empty(); }
};

/// An 8-bit image in display (sRGB-encoded) values, row-major from the top, R G B per pixel.
struct ImageRgb8 {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
};

}  // namespace imphoton
