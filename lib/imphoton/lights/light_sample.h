#pragma once
// What every light returns when sampled from a receiving point (next-event estimation).
#include <optional>

#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"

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

}  // namespace imphoton
