#pragma once
// The render-ready scene: geometry in an Embree BVH, materials, lights and the camera, all in
// render coordinates = world coordinates translated so that the camera sits at the origin
// (pbrt-v4's camera-world space). Floats are densest near zero, so the geometry closest to
// the eye — the optics of a HUD — gets the finest precision.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "imphoton/core/distribution.h"
#include "imphoton/geometry/embree_scene.h"
#include "imphoton/geometry/offset.h"
#include "imphoton/lights/light.h"
#include "imphoton/lights/light_selector.h"
#include "imphoton/scene/description.h"
#include "imphoton/scene/hit.h"

namespace imphoton {

/// Which kinds of light transport a scene can have, decided from its materials and shapes
/// (conservatively: "true" means "possible").
struct TransportAnalysis {
    bool caustics = false;  ///< a delta surface can carry light to a non-delta one (L S+ D)
    bool indirect = false;  ///< light can reach a non-delta surface after a non-delta bounce
    std::string causticsReason, indirectReason;
    /// A polarized emitter, a polarizer sheet or s/p coating, a camera analyzer or
    /// render.polarization "on": camera and light paths carry polarization along their
    /// specular chains (integrators/polarized_chain.h); without, the scalar code runs.
    bool polarized = false;
    std::string polarizedReason;
    /// A light at infinity (sun, sky, environment map) carries light paths.
    bool lightsAtInfinity = false;
};

struct SceneBuildReport {
    size_t triangles = 0;
    size_t degenerateTrianglesDropped = 0;
    std::vector<std::string> warnings;
};

class Scene {
  public:
    /// Validates and builds; throws InputError naming the object or light at fault.
    static std::unique_ptr<Scene> build(const SceneDescription& desc,
                                        SceneBuildReport* report = nullptr);

    bool intersect(const Ray& ray, SurfaceHit* hit) const;
    /// intersect() for up to EmbreeScene::kPacketSize coherent rays at once (camera rays of
    /// neighbouring samples); found[i] says whether rays[i] hit.
    void intersectPacket(const Ray* rays, int n, SurfaceHit* hits, bool* found) const;
    /// True when nothing blocks the segment from the surface point to the light sample.
    bool visible(const SurfaceHit& from, const LightSample& ls) const {
        const auto r = shadowRay(from, ls);
        return !r || !m_embree.occluded(*r);
    }
    /// The segment visible() tests, offset off both surfaces; nullopt when it is empty
    /// (nothing can block it).
    std::optional<Ray> shadowRay(const SurfaceHit& from, const LightSample& ls) const;

    const Camera& camera() const { return m_camera; }
    /// The camera's analyzer (CameraDesc); axis zero when there is none.
    Vec3 analyzerAxis() const { return m_analyzerAxis; }
    double analyzerTransmittance() const { return m_analyzerTransmittance; }
    double analyzerExtinction() const { return m_analyzerExtinction; }
    const Material& material(uint32_t id) const { return m_materials[id]; }
    const std::vector<Light>& lights() const { return m_lights; }
    /// Lights chosen by flux: for emitting photons.
    const Distribution1D& lightSelection() const { return m_lightSelection; }
    /// Lights chosen for next-event estimation at a receiver (lights/light_selector.h).
    const DirectLightSelector& directLights() const { return m_directLights; }
    const std::vector<uint32_t>& infiniteLights() const { return m_infinite; }
    /// The lights at infinity the camera sees directly (through windows at most): all of
    /// them, but the sun when the description hides its disc (cameraSeesSunDisc).
    const std::vector<uint32_t>& infiniteLightsSeenDirectly() const { return m_infiniteSeen; }
    /// The name of the object an Embree geometry id belongs to (SurfaceHit::geomId).
    const std::string& objectName(uint32_t geomId) const { return m_geomNames[geomId]; }
    /// Radius of the bounding sphere of the geometry (m), for the power of infinite lights.
    float radius() const { return m_radius; }
    /// Centre of that bounding sphere (render coordinates).
    Vec3 center() const { return m_center; }
    /// Bounding sphere of the delta surfaces (mirror, glass, coating); radius 0 when there
    /// are none. Every L S+ D path from a light at infinity enters it first, so caustic
    /// photons of such lights are emitted toward it, not over the whole scene.
    float deltaRadius() const { return m_deltaRadius; }
    Vec3 deltaCenter() const { return m_deltaCenter; }
    /// Whether some surface is glass or a transmitting coating: then light from infinity
    /// reaches a point through windows as well (integrators/window_chain.h).
    bool hasWindows() const { return m_windows; }
    /// World position of the render-coordinate origin.
    Vec3d origin() const { return m_origin; }
    size_t triangleCount() const { return m_triangleCount; }
    const TransportAnalysis& transport() const { return m_transport; }
    /// The bare intersection backend (benchmarks compare against it).
    const EmbreeScene& embree() const { return m_embree; }
    /// Spawn a ray leaving the hit in direction w, offset off the surface. Inline: it runs
    /// once per path vertex, and a call would return the ray through memory.
    Ray spawnRay(const SurfaceHit& h, Vec3 w) const {
        return {offsetRayOrigin(h.p, h.pError, h.ng, w), w};
    }

  private:
    Scene() = default;
    /// The surface point of an Embree hit: position with its error bound, normals, uv.
    void reconstructHit(const Ray& ray, const RayHit& rh, SurfaceHit* h) const;
    /// What a hit on a triangle needs, in one 48-byte record per triangle: the corners and
    /// the unit face normal without going through the index buffer (ray-vertex work is
    /// bound by the latency of those dependent loads, not by arithmetic).
    struct HitTriangle {
        Vec3 p0, p1, p2, ng;
    };
    struct GeomInfo {
        const TriangleMesh* mesh = nullptr;
        const HitTriangle* triangles = nullptr;  // meshes only, by primitive id
        bool perVertexAttributes = false;  // shading normals or texture coordinates to interpolate
        const Sphere* sphere = nullptr;
        uint32_t material = 0;
        int32_t light = -1;
        bool textured = false;  // texture coordinates are needed only for textured materials
    };

    /// The bounds of the geometry and of its delta surfaces, grown as objects are added.
    struct Bounds {
        Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
        Vec3 dlo = lo, dhi = hi;
        void grow(Vec3 p, bool delta);
    };
    /// The build's steps: each object into Embree (and an area light if it emits), then
    /// the described lights, then light selection and the transport analysis.
    void addObject(const ObjectDesc& o, Bounds* b, SceneBuildReport* rep);
    /// Both return the Embree geometry id.
    uint32_t addSphere(const ObjectDesc& o, GeomInfo gi, Bounds* b);
    uint32_t addMesh(TriangleMesh m, GeomInfo gi, Bounds* b);
    void addLights(const std::vector<LightDesc>& lights, bool cameraSeesSunDisc);

    EmbreeScene m_embree;
    std::deque<TriangleMesh> m_meshes;  // deque: stable addresses for Embree and lights
    std::deque<Sphere> m_spheres;
    std::deque<std::vector<HitTriangle>> m_hitTriangles;  // one vector per mesh
    std::vector<GeomInfo> m_geoms;                        // by Embree geometry id
    std::vector<Material> m_materials;
    std::vector<Light> m_lights;
    std::vector<uint32_t> m_infinite, m_infiniteSeen;
    std::vector<std::string> m_geomNames;  // by Embree geometry id
    Distribution1D m_lightSelection;
    DirectLightSelector m_directLights;
    Camera m_camera;
    Vec3 m_analyzerAxis{0.f, 0.f, 0.f};
    double m_analyzerTransmittance = 1, m_analyzerExtinction = INFINITY;
    Vec3d m_origin;
    float m_radius = 1;
    Vec3 m_center;
    float m_deltaRadius = 0;
    Vec3 m_deltaCenter;
    bool m_windows = false;
    size_t m_triangleCount = 0;
    TransportAnalysis m_transport;
};

}  // namespace imphoton
