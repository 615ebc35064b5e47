#pragma once
// Self-intersection without a global epsilon (after pbrt-v4, Pharr, Jakob & Humphreys, "Physically Based Rendering", 4th ed., §6.8.6).
//
// Every hit point carries a conservative per-axis error bound `err`. A secondary ray starts
// at p moved along the geometric normal by |n|·err toward the side it leaves through, then
// rounded one more ulp away. The offset therefore scales with the coordinates involved: sub-
// micrometre for a millimetre optic near the camera, millimetres for a 10 km ground plane
// whose vertices are kilometres away. Scenes are translated so the camera sits at the origin
// (scene/scene.cpp), which keeps the geometry that matters most in the most precise range.
#include "imphoton/core/vec.h"

namespace imphoton {

inline Vec3 offsetRayOrigin(Vec3 p, Vec3 err, Vec3 ng, Vec3 w) {
    const float d = dot(abs(ng), err);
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
