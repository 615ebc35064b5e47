#pragma once
// What a HUD condition's metrics say, in words: whether the bright spot is noticed, whether
// the symbol passes the criteria, and the LED luminances that satisfy both.
#include <string>

#include "imphoton/hud/hud_metrics.h"

namespace imphoton::hud {

/// "a … b cd/m²", or why there is no such range.
std::string ledRangeText(const HudMetrics& m);

/// One sentence: "NAME: the spot is noticeable (VL …); the symbol passes (CR …). LED
/// luminance satisfying both: …."
std::string findingText(const std::string& name, const HudMetrics& m, const Criteria& c);

}  // namespace imphoton::hud
