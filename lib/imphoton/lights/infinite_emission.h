#pragma once
// Emission of lights at infinity (sun, sky, environment map): a ray arriving from the sampled
// direction, starting on a disk of the scene's bounding radius centred on the scene and
// pushed out to the bounding sphere; its flux Le pi R² / pdfDir.
#include <cmath>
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

/// Moves the origin of a ray from infinity back along it to where the line enters the sphere
/// (center, radius) that bounds the whole scene. A path aimed at a smaller sphere (a HUD's
/// optics, an opening) starts on a disc just outside that sphere; whatever lies between it
/// and the light — a roof, a building — must still cast its shadow. The line is unchanged.
inline Ray startOutside(Ray r, Vec3 center, float radius) {
    const Vec3 w = r.o - center;
    const float b = dot(w, r.d);  // r.d is unit
    const float disc = b * b - lengthSquared(w) + radius * radius;
    if (disc <= 0.f) return r;  // the line misses the scene: nothing can shade it
    const float back = b + std::sqrt(disc);
    if (back > 0.f) r.o = r.o - r.d * (1.001f * back);
    return r;
}

}  // namespace imphoton
