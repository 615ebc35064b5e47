#pragma once
// A ray–surface hit with everything shading needs.
#include <cstdint>

#include "imphoton/core/vec.h"

namespace imphoton {

struct SurfaceHit {
    Vec3 p;       ///< position, computed from barycentrics (not o + t d)
    Vec3 pError;  ///< conservative per-axis bound on the error of p
    Vec3 ng;      ///< unit geometric normal, on the surface's outside (winding / outward)
    Vec3 ns;      ///< unit shading normal, same side as ng
    Vec2 uv;
    float t = 0;
    uint32_t geomId = 0, primId = 0;
    uint32_t materialId = 0;
    int32_t lightId = -1;  ///< index of the AreaLight of this object, -1 if not emissive
};

}  // namespace imphoton
