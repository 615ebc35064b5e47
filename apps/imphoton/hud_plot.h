#pragma once
// The figure of `imphoton hud --plot`: one panel per eye point, laid out as the eyebox is seen
// from behind the driver, each with the ideal image grid (grey), the traced one with its
// deviations magnified (blue) and the ghost offsets magnified (red).
#include <string>

#include "imphoton/hud/eyebox_optics.h"

namespace imphoton::cli {

void writeEyeboxPlot(const std::string& path, const hud::EyeboxOptics& r);

}  // namespace imphoton::cli
