#pragma once
// Lambertian reflector, scattering on both sides. f = rho / pi.
// Scene keys: "reflectance" (grey or [r,g,b], 0..1, required).
#include "imphoton/core/sampling.h"
#include "imphoton/materials/bsdf.h"

namespace imphoton {

struct DiffuseBsdf {
    Rgb rho;

    Rgb f(Vec3 wo, Vec3 wi, TransportMode) const {
        return local::sameHemisphere(wo, wi) ? rho * kInvPi : Rgb();
    }
    float pdf(Vec3 wo, Vec3 wi, TransportMode) const {
        return local::sameHemisphere(wo, wi) ? cosineHemispherePdf(std::fabs(wi.z)) : 0.f;
    }
    std::optional<BsdfSample> sample(Vec3 wo, float, Vec2 u, TransportMode) const {
        Vec3 wi = sampleCosineHemisphere(u);
        if (wo.z < 0.f) wi.z = -wi.z;
        const float p = cosineHemispherePdf(std::fabs(wi.z));
        if (p <= 0.f) return std::nullopt;
        return BsdfSample{wi, rho * kInvPi, p, false, false};
    }
    bool isDelta() const { return false; }
    Rgb albedo() const { return rho; }
};

/// Scatters nothing: the path ends here.
struct AbsorberBsdf {
    Rgb f(Vec3, Vec3, TransportMode) const { return {}; }
    float pdf(Vec3, Vec3, TransportMode) const { return 0.f; }
    std::optional<BsdfSample> sample(Vec3, float, Vec2, TransportMode) const {
        return std::nullopt;
    }
    bool isDelta() const { return false; }
    Rgb albedo() const { return {}; }
};

}  // namespace imphoton
