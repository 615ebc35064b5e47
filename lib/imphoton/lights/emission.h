#pragma once
// Photon emission: a ray leaving a light with the flux it carries (lm per emitted path,
// before dividing by the number of paths). Used by the photon methods' forward passes.
//
// weight = Le cos / (pdfPos pdfDir), so that the mean over emitted paths of weight is the
// light's flux. Lights at infinity emit from a disk of the scene's bounding radius placed
// outside the scene, perpendicular to the sampled direction (pdfPos = 1 / (pi R²)).
#include <optional>

#include "imphoton/core/rng.h"
#include "imphoton/geometry/ray.h"
#include "imphoton/lights/light.h"

namespace imphoton {

struct EmissionSample {
    Ray ray;
    Rgb weight;     ///< flux per path (lm), light selection not yet divided out
    Vec3 nLight;    ///< surface normal at the origin (area lights), else the direction
    Vec3 errLight;  ///< error bound of the origin (area lights), else zero
    bool onSurface = false;
};

/// Samples an emitted ray from light `l`; `center`/`radius` bound the scene.
std::optional<EmissionSample> sampleEmission(const Light& l, Vec3 center, float radius, Pcg32& rng);

}  // namespace imphoton
