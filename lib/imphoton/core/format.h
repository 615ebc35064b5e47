#pragma once
// Numbers as text for reports and findings.
#include <cmath>
#include <cstdio>
#include <string>

namespace imphoton {

/// `digits` significant digits, "–" when not finite.
inline std::string formatNumber(double v, int digits) {
    if (!std::isfinite(v)) return "–";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

/// `decimals` digits after the point ("%.*f"): figures in a fixed unit (mm, mrad, %).
inline std::string formatFixed(double v, int decimals) {
    char b[352];  // DBL_MAX has 309 digits before the point
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

/// Bytes as gigabytes: "1.6 GB", "320 GB", "320000 GB".
inline std::string formatGigabytes(double bytes) {
    char b[64];
    if (bytes >= 1e12)
        std::snprintf(b, sizeof b, "%.0f GB", bytes / 1e9);
    else
        std::snprintf(b, sizeof b, "%.*g GB", bytes < 1e10 ? 2 : 3, bytes / 1e9);
    return b;
}

}  // namespace imphoton
