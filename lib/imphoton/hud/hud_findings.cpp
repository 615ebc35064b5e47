#include "imphoton/hud/hud_findings.h"

#include <sstream>

#include "imphoton/core/format.h"

namespace imphoton::hud {

namespace {
std::string num(double v) {
    return formatNumber(v, 3);
}
std::string num(const std::optional<double>& v) {
    return v ? num(*v) : "–";
}
}  // namespace

std::string ledRangeText(const HudMetrics& m) {
    const std::string lo = m.ledMinForSymbol ? num(*m.ledMinForSymbol) : "never";
    const std::string hi = m.ledMaxForSpot ? num(*m.ledMaxForSpot) : "any";
    if (!m.ledMinForSymbol) return "none (the symbol fails at any LED luminance)";
    if (m.ledMaxForSpot && *m.ledMaxForSpot <= *m.ledMinForSymbol)
        return "none: the symbol needs ≥ " + lo + " cd/m², the spot shows from " + hi + " cd/m²";
    return lo + " … " + (m.ledMaxForSpot ? hi : "∞") + " cd/m²";
}

std::string findingText(const std::string& name, const HudMetrics& m, const Criteria& c) {
    std::ostringstream s;
    s << name << ": the spot is " << (m.spotNoticed ? "noticeable" : "not noticeable") << " (VL "
      << num(m.spotVl) << (m.spotNoticed ? " ≥ " : " < ") << num(c.spotMaxVl) << ", "
      << num(m.spot.mean) << " against " << num(m.background.mean) << " cd/m²); the symbol "
      << (m.symbolPasses ? "passes" : "fails") << " (CR " << num(m.symbolContrastRatio) << ", VL "
      << num(m.symbolVl) << "; needs CR ≥ " << num(c.symbolMinContrastRatio) << " and VL ≥ "
      << num(c.symbolMinVl) << "). LED luminance satisfying both: " << ledRangeText(m) << ".";
    return s.str();
}

}  // namespace imphoton::hud
