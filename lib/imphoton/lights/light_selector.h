#pragma once
// Which light next-event estimation samples at a receiving point. Selection by flux alone
// starves nearby lamps when a sky or the sun is present (their flux grows with the scene's
// area, their illuminance does not); here each light is weighted by a cheap bound on the
// illuminance it can give at the point:
//   point, spot: I / d² (spot: times its falloff toward the point)
//   emitting surface: L * min(pi, A / d²), d to its centroid (never 0, so nothing is missed)
//   sun: its normal illuminance; sky and environment map: pi L
// With more than kMaxLocal lights the flux distribution is used (O(1) per sample). The same
// pmf is evaluated for MIS when a BSDF-sampled ray finds a light.
#include <vector>

#include "imphoton/core/distribution.h"
#include "imphoton/lights/light.h"

namespace imphoton {

class DirectLightSelector {
  public:
    static constexpr size_t kMaxLocal = 16;

    DirectLightSelector() = default;
    DirectLightSelector(const std::vector<Light>* lights, const Distribution1D* byPower);

    /// Index of the light to sample for a receiver at p, and its probability.
    size_t sample(Vec3 p, float u, float* pmf) const;
    float pmf(Vec3 p, size_t i) const;

  private:
    float weights(Vec3 p, float* w) const;  // returns the sum

    const std::vector<Light>* m_lights = nullptr;
    const Distribution1D* m_byPower = nullptr;
    std::vector<float> m_constant;  // the position-independent part of each weight
};

}  // namespace imphoton
