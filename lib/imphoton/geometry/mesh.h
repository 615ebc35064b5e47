#pragma once
// Triangle meshes as flat arrays (what Embree and VTK both hold), in render coordinates.
#include <array>
#include <cstdint>
#include <vector>

#include "imphoton/core/vec.h"

namespace imphoton {

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;  ///< optional per-vertex shading normals (empty = flat)
    std::vector<Vec2> uvs;      ///< optional per-vertex texture coordinates
    std::vector<std::array<uint32_t, 3>> triangles;
    /// Unit geometric normal per triangle, (p1 - p0) x (p2 - p0) normalised; filled by
    /// Scene::build so that no hit or light sample recomputes it.
    std::vector<Vec3> faceNormals;
};

/// An exact sphere (Embree user geometry): optics want true normals, not facets.
struct Sphere {
    Vec3 center;
    float radius = 0;
};

}  // namespace imphoton
