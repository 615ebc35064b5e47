#pragma once
// Numbers as text for reports and findings: `digits` significant digits, "–" when not finite.
#include <cmath>
#include <cstdio>
#include <string>

namespace imphoton {

inline std::string formatNumber(double v, int digits) {
    if (!std::isfinite(v)) return "–";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

}  // namespace imphoton
