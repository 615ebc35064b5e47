#pragma once
// Environment map: a latitude–longitude image of luminance in cd/m², importance-sampled by
// luminance × sin(theta). Layout (Z up): column u = phi / 2pi with phi = atan2(y, x)
// measured from +X toward +Y; row v = theta / pi with theta from the zenith, so the top row
// is the zenith and the bottom row the nadir.
//
// Next-event estimation toward a receiver with normal n draws from the upper half of the
// image (rows above the horizon) with probability p_up(n) and from the lower half otherwise,
// each half by luminance x sin(theta); p_up(n) is the share of the receiver's irradiance that
// a half of uniform luminance would give: S_up (1 + n_z) / 2 against S_down (1 - n_z) / 2
// (S: the half's luminance x solid angle), kept within [kMinHalf, 1 - kMinHalf] when both
// halves shine. Without it a CIE sky over a ground of reflectance 0.15 (whose lower half is
// about as bright as its upper one) sent half of a road's sky samples below the road.
// Emission (light paths) and power use the whole image.
// Scene keys: "file" (EXR, linear RGB in cd/m²), "scale" (default 1).
#include <memory>

#include "imphoton/core/distribution.h"
#include "imphoton/core/image.h"
#include "imphoton/core/rng.h"
#include "imphoton/lights/infinite_emission.h"
#include "imphoton/lights/light_sample.h"

namespace imphoton {

class EnvMapLight {
  public:
    EnvMapLight(std::shared_ptr<const ImageRgb> image, float scale);

    /// The least probability of either half toward a receiver, when both halves shine.
    static constexpr float kMinHalf = 0.05f;

    Rgb Le(Vec3 w) const;
    /// The whole image by luminance x sin(theta): emission from the scene's disc.
    float pdfLi(Vec3 w) const;
    std::optional<LightSample> sampleLi(Vec3 p, Vec2 u) const;
    /// Toward a receiver at p whose normal on the side it receives from is n.
    float pdfLi(Vec3 w, Vec3 n) const;
    std::optional<LightSample> sampleLi(Vec3 p, Vec3 n, Vec2 u) const;
    /// The probability of drawing from the upper half for a receiver of normal n.
    float upperShare(Vec3 n) const;
    float power(float sceneRadius) const;
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2 u2, Pcg32&, Vec3 center,
                                           float radius) const {
        const auto ls = sampleLi(center, u1);
        if (!ls || ls->pdf <= 0.f) return std::nullopt;
        return emitFromInfinity(ls->wi, ls->pdf, ls->L, center, radius, u2);
    }
    float selectionWeight() const { return kPi * power(1.f) / (kPi * kPi); }
    float weightAt(Vec3, float w) const { return w; }
    std::optional<LightBound> bounds() const { return std::nullopt; }
    static constexpr bool kAtInfinity = true;

    static Vec3 directionOf(Vec2 uv);
    static Vec2 uvOf(Vec3 w);

  private:
    std::shared_ptr<const ImageRgb> m_image;
    float m_scale;
    Distribution2D m_dist;
    Distribution2D m_half[2];  ///< the upper rows' and the lower rows' (the other half zero)
    double m_halfSum[2] = {0, 0};
    Rgb m_mean;
};

}  // namespace imphoton
