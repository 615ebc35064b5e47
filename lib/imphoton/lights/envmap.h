#pragma once
// Environment map: a latitude–longitude image of luminance in cd/m², importance-sampled by
// luminance × sin(theta). Layout (Z up): column u = phi / 2pi with phi = atan2(y, x)
// measured from +X toward +Y; row v = theta / pi with theta from the zenith, so the top row
// is the zenith and the bottom row the nadir.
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

    Rgb Le(Vec3 w) const;
    float pdfLi(Vec3 w) const;
    std::optional<LightSample> sampleLi(Vec3 p, Vec2 u) const;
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
    Rgb m_mean;
};

}  // namespace imphoton
