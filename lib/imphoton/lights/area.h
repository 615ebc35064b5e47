#pragma once
// An emissive object (every triangle of an emitter mesh, or an emitter sphere) as one light.
// Emitted points are sampled uniformly by area, which for a uniform luminance is sampling by
// power; objects are chosen by power in light_selector.h. For next-event estimation a sphere
// seen from outside is sampled uniformly over the cone it subtends (sampleLi, pdfLi). Emission is
// Lambertian: luminance L (cd/m², optionally textured) on the side the normal faces, or both with
// "two_sided".
#include "imphoton/core/distribution.h"
#include "imphoton/core/rng.h"
#include "imphoton/geometry/mesh.h"
#include "imphoton/lights/light_sample.h"
#include "imphoton/materials/material.h"

namespace imphoton {

class AreaLight {
  public:
    AreaLight(const TriangleMesh* mesh, const Material* material);
    AreaLight(const Sphere* sphere, const Material* material);

    struct SurfacePoint {
        Vec3 p, n, err;  ///< position, unit normal (outside), error bound of p
        Vec2 uv;
    };
    /// A point uniformly distributed over the light's area (pdf 1 / area()).
    std::optional<SurfacePoint> samplePoint(Vec2 u) const;
    std::optional<LightSample> sampleLi(Vec3 p, Vec2 u) const;
    /// Solid-angle pdf at p of having sampled the point pl (normal nl) on this light.
    float pdfLi(Vec3 p, Vec3 pl, Vec3 nl) const;
    /// An emitted ray: a point by area, a cosine-distributed direction (on either side,
    /// chosen with rng, when two-sided).
    std::optional<EmissionSample> sampleLe(Vec2 u1, Vec2 u2, Pcg32& rng, Vec3, float) const;
    float power(float sceneRadius = 0) const;
    float selectionWeight() const { return material().meanEmission().luminance(); }
    float weightAt(Vec3 p, float w) const {
        return w * std::min(kPi, area() / std::max(1e-12f, lengthSquared(centroid() - p)));
    }
    std::optional<LightBound> bounds() const { return LightBound{m_centroid, m_boundingRadius}; }
    static constexpr bool kAtInfinity = false;
    float area() const { return m_area; }
    /// Area-weighted centre of the emitting surface.
    Vec3 centroid() const { return m_centroid; }
    /// Radius of a sphere about centroid() that holds the whole emitting surface.
    float boundingRadius() const { return m_boundingRadius; }
    const Material& material() const { return *m_material; }

  private:
    std::optional<LightSample> sampleSphereCone(Vec3 p, Vec2 u, float sin2Max,
                                                float oneMinusCosMax) const;
    std::optional<LightSample> makeSample(const SurfacePoint& sp, Vec3 wi, float dist,
                                          float pdf) const;
    /// Vertex k in double: the exact copy when the mesh has one, else the float vertex.
    Vec3d vertexD(uint32_t k) const {
        return m_mesh->positionsD.empty() ? toDouble(m_mesh->positions[k]) : m_mesh->positionsD[k];
    }
    /// One record per triangle for next-event estimation, so that a sample reads its
    /// corners (double, see TriangleMesh::positionsD) and normal without the index buffer.
    struct EmitterTriangle {
        Vec3d p0, p1, p2;
        Vec3 n;
    };
    std::vector<EmitterTriangle> m_emitterTriangles;
    const TriangleMesh* m_mesh = nullptr;
    const Sphere* m_sphere = nullptr;
    const Material* m_material;
    Distribution1D m_triangles;
    float m_area = 0;
    Vec3 m_centroid;
    float m_boundingRadius = 0;
};

}  // namespace imphoton
