#pragma once
// Photon emission: a ray leaving a light with the flux it carries (EmissionSample in
// light_sample.h). Used by the photon methods' forward passes; each light model emits
// (sampleLe), this draws its random numbers in one order for all of them.
#include <optional>

#include "imphoton/core/rng.h"
#include "imphoton/geometry/ray.h"
#include "imphoton/lights/light.h"

namespace imphoton {

/// Samples an emitted ray from light `l`; `center`/`radius` bound the scene.
std::optional<EmissionSample> sampleEmission(const Light& l, Vec3 center, float radius, Pcg32& rng);

}  // namespace imphoton
