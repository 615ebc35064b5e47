#pragma once
// Self-intersection without a global epsilon (after pbrt-v4, Pharr, Jakob & Humphreys, "Physically
// Based Rendering", 4th ed., §6.8.6).
//
// Every hit point carries a conservative per-axis error bound `err`. A secondary ray starts
// at p moved along the geometric normal by |n|·err toward the side it leaves through, then
// rounded one more ulp away. The offset therefore scales with the coordinates involved: sub-
// micrometre for a millimetre optic near the camera, millimetres for a 10 km ground plane
// whose vertices are kilometres away. Scenes are translated so the camera sits at the origin
// (scene/scene.cpp), which keeps the geometry that matters most in the most precise range.
#include <algorithm>
#include <limits>

#include "imphoton/core/vec.h"

namespace imphoton {

inline Vec3 offsetRayOrigin(Vec3 p, Vec3 err, Vec3 ng, Vec3 w) {
    float d = dot(abs(ng), err);
    // A bound of exactly zero along the normal — a plane through a zero of render
    // coordinates, whose points have that coordinate exactly — would leave the origin on the
    // plane, and Embree accepts the hit at t = 0 there: push by the largest bound of the
    // other axes instead (the smallest normal float if the point is the origin itself).
    if (d == 0.f)
        d = std::max(std::max(err.x, err.y), std::max(err.z, std::numeric_limits<float>::min()));
    Vec3 offset = ng * d;
    if (dot(w, ng) < 0.f) offset = -offset;
    Vec3 po = p + offset;
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0.f)
            po[i] = nextFloatUp(po[i]);
        else if (offset[i] < 0.f)
            po[i] = nextFloatDown(po[i]);
    }
    return po;
}

}  // namespace imphoton
