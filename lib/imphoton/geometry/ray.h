#pragma once
#include "imphoton/core/vec.h"

namespace imphoton {

/// A ray o + t d for t in [0, tMax). Origins of secondary rays are already offset off the
/// surface they leave (geometry/offset.h), so no tnear epsilon is used anywhere.
struct Ray {
    Vec3 o;
    Vec3 d;
    float tMax = kInf;
};

}  // namespace imphoton
