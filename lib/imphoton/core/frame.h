#pragma once
// Orthonormal frame; local coordinates have z along the normal. Built with the
// branchless method of Duff et al. 2017 ("Building an orthonormal basis, revisited").
#include "imphoton/core/vec.h"

namespace imphoton {

struct Frame {
    Vec3 s, t, n;

    static Frame fromNormal(Vec3 n) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float b = n.x * n.y * a;
        return {Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
                Vec3(b, sign + n.y * n.y * a, -n.y), n};
    }
    Vec3 toLocal(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
    Vec3 toWorld(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace imphoton
