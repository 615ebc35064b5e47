#pragma once
// Warps from [0,1)^2 to directions and points, each with its pdf (solid angle or area).
#include "imphoton/core/math.h"
#include "imphoton/core/vec.h"

namespace imphoton {

/// Shirley–Chiu concentric map to the unit disk.
inline Vec2 sampleConcentricDisk(Vec2 u) {
    const float ux = 2.f * u.x - 1.f, uy = 2.f * u.y - 1.f;
    if (ux == 0.f && uy == 0.f) return {0.f, 0.f};
    float s, c;
    if (std::fabs(ux) > std::fabs(uy)) {
        sinCosQuarterPi((kPi / 4.f) * (uy / ux), &s, &c);  // theta = pi/4 uy/ux
        return {ux * c, ux * s};
    }
    sinCosQuarterPi((kPi / 4.f) * (ux / uy), &s, &c);  // theta = pi/2 - pi/4 ux/uy
    return {uy * s, uy * c};
}

/// Cosine-weighted hemisphere around +z; pdf = cos(theta)/pi.
inline Vec3 sampleCosineHemisphere(Vec2 u) {
    const Vec2 d = sampleConcentricDisk(u);
    return {d.x, d.y, safeSqrt(1.f - d.x * d.x - d.y * d.y)};
}
inline float cosineHemispherePdf(float cosTheta) {
    return cosTheta > 0.f ? cosTheta * kInvPi : 0.f;
}

inline Vec3 sampleUniformSphere(Vec2 u) {
    const float z = 1.f - 2.f * u.x;
    const float r = safeSqrt(1.f - z * z);
    const float phi = 2.f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}
inline constexpr float uniformSpherePdf() {
    return 1.f / (4.f * kPi);
}

inline Vec3 sampleUniformHemisphere(Vec2 u) {
    const float z = u.x;
    const float r = safeSqrt(1.f - z * z);
    const float phi = 2.f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}
inline constexpr float uniformHemispherePdf() {
    return 1.f / (2.f * kPi);
}

/// Uniform over the cone of directions within theta_max of +z. cosThetaMax is passed in
/// double-derived form by callers with tiny cones (the sun), where 1 - cos loses digits.
inline Vec3 sampleUniformCone(Vec2 u, float oneMinusCosMax) {
    const float oneMinusCos = u.x * oneMinusCosMax;
    const float cosTheta = 1.f - oneMinusCos;
    const float sinTheta = safeSqrt(oneMinusCos * (2.f - oneMinusCos));
    const float phi = 2.f * kPi * u.y;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}
inline float uniformConePdf(float oneMinusCosMax) {
    return 1.f / (2.f * kPi * oneMinusCosMax);
}

/// Uniform barycentrics on a triangle (Heitz 2019 low-distortion map is not needed here).
inline Vec2 sampleUniformTriangle(Vec2 u) {
    const float su = std::sqrt(u.x);
    return {1.f - su, u.y * su};
}

}  // namespace imphoton
