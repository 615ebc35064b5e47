#pragma once
// Emission of lights at infinity (sun, sky, environment map): a ray arriving from the sampled
// direction, starting on a disk of the scene's bounding radius centred on the scene and
// pushed out to the bounding sphere; its flux Le pi R² / pdfDir.
#include <optional>

#include "imphoton/core/frame.h"
#include "imphoton/core/sampling.h"
#include "imphoton/lights/light_sample.h"

namespace imphoton {

/// toLight: unit, toward the light; pdfDir: the solid-angle pdf of having sampled it.
inline EmissionSample emitFromInfinity(Vec3 toLight, float pdfDir, const Rgb& Le, Vec3 center,
                                       float radius, Vec2 u) {
    const Frame f = Frame::fromNormal(toLight);
    const Vec2 d = sampleConcentricDisk(u);
    EmissionSample es;
    es.ray.o = center + toLight * (1.01f * radius) + (f.s * d.x + f.t * d.y) * radius;
    es.ray.d = -toLight;
    es.weight = Le * (kPi * radius * radius / pdfDir);
    es.nLight = -toLight;
    return es;
}

}  // namespace imphoton
