#pragma once
// Rough conductor: GGX microfacets with Schlick Fresnel of normal-incidence reflectance
// "reflectance" (metal colour) and GGX width alpha = "roughness" (0 < roughness <= 1).
// Scatters on both sides (a thin metal sheet). Single scattering only, so energy is lost at
// high roughness — measurable, and tested as an upper bound.
// Scene keys: "reflectance" (default 0.9), "roughness" (default 0.2).
#include "imphoton/materials/bsdf.h"
#include "imphoton/materials/fresnel.h"
#include "imphoton/materials/microfacet.h"

namespace imphoton {

struct GgxBsdf {
    Rgb f0;
    GgxDistribution dist;

    Rgb f(Vec3 wo, Vec3 wi, TransportMode) const {
        if (!local::sameHemisphere(wo, wi)) return {};
        if (wo.z < 0.f) wo = -wo, wi = -wi;
        Vec3 wm = wo + wi;
        if (lengthSquared(wm) == 0.f) return {};
        wm = normalize(wm);
        const float denom = 4.f * wo.z * wi.z;
        if (denom <= 0.f) return {};
        return fresnelSchlick(f0, dot(wo, wm)) * (dist.D(wm) * dist.G(wo, wi) / denom);
    }
    float pdf(Vec3 wo, Vec3 wi, TransportMode) const {
        if (!local::sameHemisphere(wo, wi)) return 0.f;
        if (wo.z < 0.f) wo = -wo, wi = -wi;
        Vec3 wm = wo + wi;
        if (lengthSquared(wm) == 0.f) return 0.f;
        wm = normalize(wm);
        const float cwm = dot(wo, wm);
        if (cwm <= 0.f) return 0.f;
        return dist.Dvisible(wo, wm) / (4.f * cwm);
    }
    std::optional<BsdfSample> sample(Vec3 wo, float, Vec2 u, TransportMode mode) const {
        const bool flip = wo.z < 0.f;
        const Vec3 w = flip ? -wo : wo;
        if (w.z == 0.f) return std::nullopt;
        const Vec3 wm = dist.sampleVisibleNormal(w, u);
        Vec3 wi = wm * (2.f * dot(w, wm)) - w;
        if (wi.z <= 0.f) return std::nullopt;
        const float p = pdf(w, wi, mode);
        if (p <= 0.f) return std::nullopt;
        const Rgb fv = f(w, wi, mode);
        if (flip) wi = -wi;
        return BsdfSample{wi, fv, p, false, false};
    }
    bool isDelta() const { return false; }
    Rgb albedo() const { return f0; }
};

}  // namespace imphoton
