#pragma once
// The ray-intersection backend. This header and embree_scene.cpp are the only places that
// know Embree exists; the rest of the library sees geometry ids and barycentrics.
#include <cstdint>
#include <memory>
#include <vector>

#include "imphoton/geometry/mesh.h"
#include "imphoton/geometry/ray.h"

namespace imphoton {

inline constexpr uint32_t kInvalidId = 0xffffffffu;

struct RayHit {
    float t = kInf;
    uint32_t geomId = kInvalidId;
    uint32_t primId = kInvalidId;
    float u = 0, v = 0;  ///< triangle barycentrics of vertices 1 and 2
};

/// Sets flush-to-zero and denormals-are-zero for the calling thread, as Embree asks of
/// every thread that traces rays.
void enableFlushToZero();

class EmbreeScene {
  public:
    EmbreeScene();
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    /// Returns the geometry id; the mesh must outlive the scene (its arrays are shared).
    uint32_t addMesh(const TriangleMesh& mesh);
    /// Exact sphere as user geometry, intersected in double precision.
    uint32_t addSphere(const Sphere* sphere);
    void commit();

    bool intersect(const Ray& ray, RayHit* hit) const;
    bool occluded(const Ray& ray) const;

    /// Up to kPacketSize coherent rays (camera rays of neighbouring samples) as one Embree
    /// packet: traversal is shared while the rays stay together. hits[i] gets kInvalidId as
    /// geomId for a miss; rays past n are ignored.
    static constexpr int kPacketSize = 8;
    void intersectPacket(const Ray* rays, int n, RayHit* hits) const;
    /// occluded() for up to kPacketSize coherent rays; blocked[i] receives the answer.
    void occludedPacket(const Ray* rays, int n, bool* blocked) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace imphoton
