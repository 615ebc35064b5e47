#pragma once
// The LCD's picture: HUD symbols drawn with OpenCV (white on black, linear 0/1), so that the
// model needs no image file. Texture row 0 is the top of the picture as the driver sees it.
#include <string>

#include "imphoton/core/image.h"

namespace imphoton::hud {

/// The built-in picture `name` ("speed-arrow": a speed read-out "50" and a filled turn
/// arrow; "full-white": every pixel on; "full-black": every pixel off — the SAE J1757
/// full-white/full-black screens) at width x height. Throws InputError for an unknown name.
ImageRgb drawSymbols(const std::string& name, int width, int height);

/// Mirrors an image left to right.
ImageRgb mirrored(const ImageRgb& img);

}  // namespace imphoton::hud
