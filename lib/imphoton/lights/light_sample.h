#pragma once
// What every light returns when sampled from a receiving point (next-event estimation).
#include <optional>

#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"
#include "imphoton/geometry/ray.h"

namespace imphoton {

/// Conventions: wi points from the receiver toward the light; pdf is a solid-angle density
/// at the receiver (for delta lights: 1, with `delta` set and L already the incident
/// radiance-times-solid-angle, i.e. the illuminance on a surface facing the light).
/// For lights at a finite distance, pLight/nLight/errLight describe the sampled point so
/// that the shadow ray can be offset at both ends; `infinite` lights have dist = inf.
struct LightSample {
    Rgb L;
    Vec3 wi;
    float dist = kInf;
    float pdf = 0;
    bool delta = false;
    bool onSurface = false;
    Vec3 pLight, nLight, errLight;
};

/// A ray leaving a light and the flux it carries (lm per emitted path, before dividing by the
/// number of paths): weight = Le cos / (pdfPos pdfDir), so that the mean over emitted paths
/// is the light's flux. Lights at infinity emit from a disk of the scene's bounding radius
/// outside the scene, perpendicular to the sampled direction (pdfPos = 1 / (pi R²)).
struct EmissionSample {
    Ray ray;
    Rgb weight;     ///< flux per path (lm), light selection not yet divided out
    Vec3 nLight;    ///< surface normal at the origin (area lights), else the direction
    Vec3 errLight;  ///< error bound of the origin (area lights), else zero
    bool onSurface = false;
};

/// A sphere that holds a light at a finite distance (points: radius 0).
struct LightBound {
    Vec3 center;
    float radius = 0;
};

}  // namespace imphoton
