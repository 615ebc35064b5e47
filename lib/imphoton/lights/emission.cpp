#include "imphoton/lights/emission.h"

namespace imphoton {

std::optional<EmissionSample> sampleEmission(const Light& light, Vec3 center, float radius,
                                             Pcg32& rng) {
    const Vec2 u1{rng.uniform(), rng.uniform()}, u2{rng.uniform(), rng.uniform()};
    return std::visit([&](const auto& m) { return m.sampleLe(u1, u2, rng, center, radius); },
                      light);
}

}  // namespace imphoton
