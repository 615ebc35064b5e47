#pragma once
// Thin coated sheet, e.g. a HUD combiner film: specular reflection with reflectance R and
// straight-through transmission with transmittance T (R + T <= 1, the rest absorbed),
// independent of angle and side. The sheet has no thickness, so transmission keeps the
// direction (no refraction offset); model real windshields as two dielectric surfaces.
// Scene keys: "reflectance", "transmittance" (grey or [r,g,b]).
#include "imphoton/materials/bsdf.h"

namespace imphoton {

struct CoatedBsdf {
    Rgb R, T;

    Rgb f(Vec3, Vec3, TransportMode) const { return {}; }
    float pdf(Vec3, Vec3, TransportMode) const { return 0.f; }
    std::optional<BsdfSample> sample(Vec3 wo, float uc, Vec2, TransportMode) const {
        const float wr = R.luminance(), wt = T.luminance();
        if (wr + wt <= 0.f) return std::nullopt;
        const float pr = wr / (wr + wt);
        const float c = local::absCosTheta(wo);
        if (c == 0.f) return std::nullopt;
        if (uc < pr) return BsdfSample{local::reflectZ(wo), R / c, pr, true, false};
        return BsdfSample{-wo, T / c, 1.f - pr, true, true};
    }
    std::optional<DeltaTransmission> transmit(Vec3 wo, TransportMode) const {
        if (T.isBlack()) return std::nullopt;
        return DeltaTransmission{-wo, T, 1.f};
    }
    bool isDelta() const { return true; }
    Rgb albedo() const { return R + T; }
};

}  // namespace imphoton
