#pragma once
// Isotropic GGX / Trowbridge–Reitz microfacet distribution (Walter et al. 2007) with the
// height-correlated Smith masking–shadowing term (Heitz 2014) and visible-normal sampling
// (Heitz 2018, "Sampling the GGX distribution of visible normals", JCGT 7(4)).
#include "imphoton/core/math.h"
#include "imphoton/core/vec.h"

namespace imphoton {

struct GgxDistribution {
    float alpha;

    float D(Vec3 wm) const {
        const float c2 = wm.z * wm.z;
        if (c2 <= 0.f) return 0.f;
        const float a2 = alpha * alpha;
        const float t = c2 * (a2 - 1.f) + 1.f;
        return a2 / (kPi * t * t);
    }
    float lambda(Vec3 w) const {
        const float c2 = w.z * w.z;
        if (c2 <= 0.f) return 0.f;
        const float tan2 = (1.f - c2) / c2;
        return 0.5f * (std::sqrt(1.f + alpha * alpha * tan2) - 1.f);
    }
    float G1(Vec3 w) const { return 1.f / (1.f + lambda(w)); }
    float G(Vec3 wo, Vec3 wi) const { return 1.f / (1.f + lambda(wo) + lambda(wi)); }
    /// Density of visible normals seen from w (w.z > 0).
    float Dvisible(Vec3 w, Vec3 wm) const {
        return G1(w) / std::fabs(w.z) * D(wm) * std::fabs(dot(w, wm));
    }
    /// Visible normal for w in the upper hemisphere.
    Vec3 sampleVisibleNormal(Vec3 w, Vec2 u) const {
        const Vec3 wh = normalize(Vec3(alpha * w.x, alpha * w.y, w.z));
        const Vec3 t1 = wh.z < 0.99999f ? normalize(cross(Vec3(0, 0, 1), wh)) : Vec3(1, 0, 0);
        const Vec3 t2 = cross(wh, t1);
        const float r = std::sqrt(u.x);
        const float phi = 2.f * kPi * u.y;
        const float p1 = r * std::cos(phi);
        float p2 = r * std::sin(phi);
        const float s = 0.5f * (1.f + wh.z);
        p2 = (1.f - s) * safeSqrt(1.f - p1 * p1) + s * p2;
        const Vec3 nh = t1 * p1 + t2 * p2 + wh * safeSqrt(1.f - p1 * p1 - p2 * p2);
        return normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)));
    }
};

}  // namespace imphoton
