#pragma once
// Ideal specular reflector with an angle-independent reflectance (front-surface mirror).
// Scene keys: "reflectance" (grey or [r,g,b], default 1).
#include "imphoton/materials/bsdf.h"

namespace imphoton {

struct MirrorBsdf {
    Rgb r;

    Rgb f(Vec3, Vec3, TransportMode) const { return {}; }
    float pdf(Vec3, Vec3, TransportMode) const { return 0.f; }
    std::optional<BsdfSample> sample(Vec3 wo, float, Vec2, TransportMode) const {
        const Vec3 wi = local::reflectZ(wo);
        const float c = local::absCosTheta(wi);
        if (c == 0.f) return std::nullopt;
        return BsdfSample{wi, r / c, 1.f, true, false};
    }
    bool isDelta() const { return true; }
    Rgb albedo() const { return r; }
};

}  // namespace imphoton
