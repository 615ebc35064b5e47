#include "imphoton/io/analysis_input.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "imphoton/core/error.h"

namespace imphoton::io {

double centralPixelAngle(const ExrLuminance& e, const std::string& image, std::string proj,
                         double fov) {
    if (proj.empty()) {
        const auto it = e.attrs.strings.find("imphoton:projection");
        proj = it != e.attrs.strings.end() ? it->second : "perspective";
    }
    if (fov <= 0) {
        const auto it = e.attrs.numbers.find("imphoton:fov_deg");
        if (it == e.attrs.numbers.end())
            throw InputError(image + ": the header gives no field of view; pass --fov-deg");
        fov = it->second;
    }
    const double half = 0.5 * fov * std::numbers::pi / 180.0;
    if (proj == "perspective") return 2.0 * std::tan(half) / e.height;
    if (proj == "equidistant") return half / (0.5 * std::min(e.width, e.height));
    if (proj == "equisolid")
        return 2.0 * std::sin(0.5 * half) / (0.5 * std::min(e.width, e.height));
    throw InputError(image + ": unknown projection '" + proj + "'");
}

analysis::ContrastInput contrastInput(const ExrLuminance& e, const Mask& t, const Mask& b,
                                      double pixelAngle) {
    analysis::ContrastInput in;
    in.width = e.width;
    in.height = e.height;
    in.Y = e.Y;
    in.target = t.inside;
    in.background = b.inside;
    in.pixelSolidAngleSr = pixelAngle * pixelAngle;
    return in;
}

}  // namespace imphoton::io
