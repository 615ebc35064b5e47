#pragma once
// Isotropic point source. Scene keys: "position" [m], "intensity" [cd] (grey or [r,g,b]).
// E at distance d on a surface facing the source: I / d² (inverse-square law).
#include "imphoton/core/frame.h"
#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/lights/light_sample.h"

namespace imphoton {

/// The sample of a light at a point: L the illuminance on a surface facing it, pdf 1.
inline LightSample deltaLightSample(const Rgb& L, Vec3 wi, float dist, Vec3 position) {
    LightSample s;
    s.L = L;
    s.wi = wi;
    s.dist = dist;
    s.pdf = 1.f;
    s.delta = true;
    s.pLight = position;
    return s;
}

struct PointLight {
    Vec3 position;
    Rgb intensity;  ///< cd

    std::optional<LightSample> sampleLi(Vec3 p, Vec2) const {
        const Vec3 d = position - p;
        const float d2 = lengthSquared(d);
        if (d2 == 0.f) return std::nullopt;
        const float dist = std::sqrt(d2);
        return deltaLightSample(intensity / d2, d / dist, dist, position);
    }
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2, Pcg32&, Vec3, float) const {
        EmissionSample es;
        es.ray = {position, sampleUniformSphere(u1), kInf};
        es.weight = intensity * (4.f * kPi);
        es.nLight = es.ray.d;
        return es;
    }
    float power(float = 0) const { return 4.f * kPi * intensity.luminance(); }
    float selectionWeight() const { return intensity.luminance(); }
    float weightAt(Vec3 p, float w) const {
        return w / std::max(1e-12f, lengthSquared(position - p));
    }
    std::optional<LightBound> bounds() const { return LightBound{position, 0.f}; }
    static constexpr bool kAtInfinity = false;
};

/// Point source with a cone: full intensity inside "inner_deg" of the axis, smooth
/// (smoothstep in cos) falloff to zero at "outer_deg". Scene keys: "position", "direction",
/// "intensity" [cd, on the axis], "inner_deg" (default 30), "outer_deg" (default 35).
struct SpotLight {
    Vec3 position;
    Vec3 axis;  ///< unit
    Rgb intensity;
    float cosInner = 0, cosOuter = 0;

    float falloff(float cosTheta) const {
        if (cosTheta >= cosInner) return 1.f;
        if (cosTheta <= cosOuter) return 0.f;
        const float t = (cosTheta - cosOuter) / (cosInner - cosOuter);
        return t * t * (3.f - 2.f * t);
    }
    std::optional<LightSample> sampleLi(Vec3 p, Vec2) const {
        const Vec3 d = position - p;
        const float d2 = lengthSquared(d);
        if (d2 == 0.f) return std::nullopt;
        const float dist = std::sqrt(d2);
        const Vec3 wi = d / dist;
        const float f = falloff(dot(-wi, axis));
        if (f <= 0.f) return std::nullopt;
        return deltaLightSample(intensity * (f / d2), wi, dist, position);
    }
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2, Pcg32&, Vec3, float) const {
        const float omc = 1.f - cosOuter;
        const Frame f = Frame::fromNormal(axis);
        const Vec3 d = normalize(f.toWorld(sampleUniformCone(u1, omc)));
        const float fo = falloff(dot(d, axis));
        if (fo <= 0.f) return std::nullopt;
        EmissionSample es;
        es.ray = {position, d, kInf};
        es.weight = intensity * (fo / uniformConePdf(omc));
        es.nLight = d;
        return es;
    }
    float power(float = 0) const {
        // Exact for the constant part, midpoint rule for the smooth edge.
        return 2.f * kPi * intensity.luminance() * (1.f - 0.5f * (cosInner + cosOuter));
    }
    float selectionWeight() const { return intensity.luminance(); }
    float weightAt(Vec3 p, float w) const {
        const Vec3 d = p - position;
        const float d2 = std::max(1e-12f, lengthSquared(d));
        return w * (falloff(dot(d, axis) / std::sqrt(d2)) / d2);
    }
    std::optional<LightBound> bounds() const { return LightBound{position, 0.f}; }
    static constexpr bool kAtInfinity = false;
};

}  // namespace imphoton
