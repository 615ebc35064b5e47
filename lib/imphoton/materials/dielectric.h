#pragma once
// Smooth dielectric interface (glass, water): Fresnel reflection and refraction, total
// internal reflection, from both sides. The surface normal points to the outside medium
// (air); "ior" is the inside index relative to the outside (> 1).
// Scene keys: "ior" (default 1.5).
#include "imphoton/materials/bsdf.h"
#include "imphoton/materials/fresnel.h"

namespace imphoton {

struct DielectricBsdf {
    float eta;  ///< n_inside / n_outside

    Rgb f(Vec3, Vec3, TransportMode) const { return {}; }
    float pdf(Vec3, Vec3, TransportMode) const { return 0.f; }
    std::optional<BsdfSample> sample(Vec3 wo, float uc, Vec2, TransportMode mode) const {
        const float R = fresnelDielectric(wo.z, eta);
        const float T = 1.f - R;
        if (uc < R || T <= 0.f) {
            const Vec3 wi = local::reflectZ(wo);
            const float c = local::absCosTheta(wi);
            if (c == 0.f) return std::nullopt;
            return BsdfSample{wi, Rgb(R / c), R, true, false};
        }
        const auto t = transmit(wo, mode);
        if (!t) return std::nullopt;  // cannot happen: R = 1 then
        const float c = local::absCosTheta(t->wi);
        if (c == 0.f) return std::nullopt;
        return BsdfSample{t->wi, t->weight / c, T, true, true, t->etaRel};
    }
    /// The refracted branch alone, followed deterministically: what a shadow ray toward a
    /// light at infinity carries through a window (integrators/window_chain.h).
    std::optional<DeltaTransmission> transmit(Vec3 wo, TransportMode mode) const {
        const float T = 1.f - fresnelDielectric(wo.z, eta);
        if (T <= 0.f) return std::nullopt;
        // Relative index seen by a ray leaving along wo's side into wi's side.
        const bool entering = wo.z > 0.f;
        const float etaRel = entering ? eta : 1.f / eta;  // n_wi / n_wo
        Vec3 wi;
        const Vec3 n = entering ? Vec3(0, 0, 1) : Vec3(0, 0, -1);
        if (!refract(wo, n, etaRel, &wi)) return std::nullopt;
        const float w = mode == TransportMode::Radiance ? T / (etaRel * etaRel) : T;
        return DeltaTransmission{wi, Rgb(w), etaRel};
    }
    bool isDelta() const { return true; }
    Rgb albedo() const { return Rgb(1.f); }
};

}  // namespace imphoton
