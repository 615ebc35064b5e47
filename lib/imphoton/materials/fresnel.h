#pragma once
// Fresnel equations for unpolarised light (Born & Wolf §1.5; pbrt-v4 FrDielectric).
#include <algorithm>

#include "imphoton/core/math.h"
#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"

namespace imphoton {

/// Reflectance of a smooth dielectric interface. cosThetaI is measured against the normal
/// on the outside; eta = n_inside / n_outside. A negative cosine means the light arrives
/// from the inside. Returns 1 under total internal reflection.
inline float fresnelDielectric(float cosThetaI, float eta) {
    cosThetaI = clamp(cosThetaI, -1.f, 1.f);
    if (cosThetaI < 0.f) {
        eta = 1.f / eta;
        cosThetaI = -cosThetaI;
    }
    const float sin2ThetaI = 1.f - cosThetaI * cosThetaI;
    const float sin2ThetaT = sin2ThetaI / (eta * eta);
    if (sin2ThetaT >= 1.f) return 1.f;
    const float cosThetaT = safeSqrt(1.f - sin2ThetaT);
    const float rParl = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
    const float rPerp = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
    return 0.5f * (rParl * rParl + rPerp * rPerp);
}

/// Reflectances of a smooth dielectric interface for light polarised perpendicular (s) and
/// parallel (p) to the plane of incidence, in double precision (the HUD's optical analysis);
/// arguments as fresnelDielectric. Their mean is fresnelDielectric.
struct FresnelSP {
    double s = 1, p = 1;
};
inline FresnelSP fresnelDielectricSP(double cosThetaI, double eta) {
    cosThetaI = std::clamp(cosThetaI, -1.0, 1.0);
    if (cosThetaI < 0) {
        eta = 1 / eta;
        cosThetaI = -cosThetaI;
    }
    const double sin2ThetaT = (1 - cosThetaI * cosThetaI) / (eta * eta);
    if (sin2ThetaT >= 1) return {};
    const double cosThetaT = std::sqrt(1 - sin2ThetaT);
    const double rp = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
    const double rs = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
    return {rs * rs, rp * rp};
}

/// Refraction of w (pointing away from the surface, on the side of n) through the
/// interface with relative index eta = n_transmitted / n_incident. False under TIR.
inline bool refract(Vec3 wi, Vec3 n, float eta, Vec3* wt) {
    const float cosThetaI = dot(n, wi);
    const float sin2ThetaI = std::max(0.f, 1.f - cosThetaI * cosThetaI);
    const float sin2ThetaT = sin2ThetaI / (eta * eta);
    if (sin2ThetaT >= 1.f) return false;
    const float cosThetaT = safeSqrt(1.f - sin2ThetaT);
    *wt = -wi / eta + n * (cosThetaI / eta - cosThetaT);
    return true;
}

/// Schlick's approximation with a coloured normal-incidence reflectance (metals).
inline Rgb fresnelSchlick(Rgb f0, float cosTheta) {
    const float m = clamp(1.f - cosTheta, 0.f, 1.f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (Rgb(1.f) - f0) * m5;
}

}  // namespace imphoton
