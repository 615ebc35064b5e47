#pragma once
// The sun as a uniform disk at infinity of angular diameter 0.533° (the mean; 0.524°–0.542° over
// the year), given by its direction and the illuminance it produces on a surface normal to it. For
// a uniform disk of angular radius a, E_normal = L * pi * sin²(a), so L = E_normal / (pi sin²a):
// about 1.5e9 cd/m² for 100 klx. Scene keys: "direction" (toward the sun, need not be unit),
// "illuminance" [lx, normal], "angular_diameter_deg" (default 0.533).
#include "imphoton/core/frame.h"
#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/lights/infinite_emission.h"
#include "imphoton/lights/light_sample.h"

namespace imphoton {

struct SunLight {
    Vec3 direction;  ///< unit, toward the sun
    Rgb radiance;    ///< cd/m² on the disk
    float oneMinusCosMax = 0;
    Frame frame;

    static SunLight make(Vec3 dir, Rgb normalIlluminance, double angularDiameterDeg) {
        SunLight s;
        s.direction = normalize(dir);
        const double a = 0.5 * angularDiameterDeg * 3.14159265358979323846 / 180.0;
        const double sinA = std::sin(a);
        // 1 - cos a = 2 sin²(a/2), exact in float for tiny disks.
        s.oneMinusCosMax = static_cast<float>(2.0 * std::sin(0.5 * a) * std::sin(0.5 * a));
        s.radiance =
            normalIlluminance * static_cast<float>(1.0 / (3.14159265358979323846 * sinA * sinA));
        s.frame = Frame::fromNormal(s.direction);
        return s;
    }
    bool inDisk(Vec3 w) const {
        // 1 - cos(angle) computed as |w - dir|²/2, stable for tiny angles.
        return 0.5f * lengthSquared(w - direction) <= oneMinusCosMax;
    }
    Rgb Le(Vec3 w) const { return inDisk(w) ? radiance : Rgb(); }
    float pdfLi(Vec3 w) const { return inDisk(w) ? uniformConePdf(oneMinusCosMax) : 0.f; }
    std::optional<LightSample> sampleLi(Vec3, Vec2 u) const {
        LightSample s;
        s.wi = normalize(frame.toWorld(sampleUniformCone(u, oneMinusCosMax)));
        s.L = radiance;
        s.pdf = uniformConePdf(oneMinusCosMax);
        return s;
    }
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2 u2, Pcg32&, Vec3 center,
                                           float radius) const {
        const Vec3 toLight = normalize(frame.toWorld(sampleUniformCone(u1, oneMinusCosMax)));
        return emitFromInfinity(toLight, uniformConePdf(oneMinusCosMax), radiance, center, radius,
                                u2);
    }
    float power(float sceneRadius) const {
        return radiance.luminance() * kPi * oneMinusCosMax * (2.f - oneMinusCosMax) * kPi *
               sceneRadius * sceneRadius;
    }
    float selectionWeight() const {
        return radiance.luminance() * kPi * oneMinusCosMax * (2.f - oneMinusCosMax);
    }
    float weightAt(Vec3, float w) const { return w; }
    std::optional<LightBound> bounds() const { return std::nullopt; }
    static constexpr bool kAtInfinity = true;
};

/// Sky of uniform luminance over the upper hemisphere (z > 0); nothing below the horizon
/// (model the ground as geometry). A horizontal diffuse plane receives E = pi L.
/// Scene keys: "model": "uniform", "luminance" [cd/m²].
struct UniformSkyLight {
    Rgb luminance;

    Rgb Le(Vec3 w) const { return w.z > 0.f ? luminance : Rgb(); }
    float pdfLi(Vec3 w) const { return cosineHemispherePdf(w.z); }
    std::optional<LightSample> sampleLi(Vec3, Vec2 u) const {
        // Cosine-weighted about the zenith: what a horizontal receiver wants.
        LightSample s;
        s.wi = sampleCosineHemisphere(u);
        s.pdf = cosineHemispherePdf(s.wi.z);
        if (s.pdf <= 0.f) return std::nullopt;
        s.L = luminance;
        return s;
    }
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2 u2, Pcg32&, Vec3 center,
                                           float radius) const {
        const auto ls = sampleLi(center, u1);
        if (!ls || ls->pdf <= 0.f) return std::nullopt;
        return emitFromInfinity(ls->wi, ls->pdf, ls->L, center, radius, u2);
    }
    float power(float sceneRadius) const {
        return luminance.luminance() * kPi * kPi * sceneRadius * sceneRadius;
    }
    float selectionWeight() const { return kPi * luminance.luminance(); }
    float weightAt(Vec3, float w) const { return w; }
    std::optional<LightBound> bounds() const { return std::nullopt; }
    static constexpr bool kAtInfinity = true;
};

}  // namespace imphoton
