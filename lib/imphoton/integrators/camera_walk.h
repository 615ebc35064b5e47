#pragma once
// The camera path, walked once for every method (pt, pm, cpim): the rays and their count,
// the camera ray's precomputed first hit, the path length, the BSDF at each vertex, the
// scattering and its bookkeeping (camera_path.h), the Russian roulette, and polarization along
// the path's specular chains (polarized_chain.h). What a method does with the path — which
// emission it counts, what it estimates at a non-delta vertex (next-event estimation, the
// caustic map, an imphoton, the first-vertex filter) and whether the path ends there — are
// its hooks, called in the walk's order:
//
//   escaped(ray, st, nonDelta)          the ray left the scene (a light at infinity is
//                                       unpolarized: the chain's factor is already in st.beta)
//   emitter(ray, hit, mat, st, nonDelta, polarized)
//                                       the ray hit an emitter; `polarized` is the factor of
//                                       the polarized chain for its light (1 in scalar scenes),
//                                       to multiply the emission by before st.beta
//   truncated()                         only with kStopsAtLastVertex: the vertex at depth
//                                       maxDepth - 1 ends the path after its emission
//   nonDeltaVertex(vertex, st, rng)     after the chain has depolarized into st.beta;
//                                       Walk::Stop ends the path there
//
// kStopsAtLastVertex: the path tracer's maxDepth counts the next-event segment, so its last
// vertex neither estimates nor scatters; the photon methods' last vertex still does both (the
// walk then ends for want of depth). A template, so that the hooks inline into the walk: the
// path tracer's loop is the hottest of the renderer.
#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/camera_path.h"
#include "imphoton/integrators/polarized_chain.h"

namespace imphoton {

/// A non-delta vertex of the camera path, as the hooks see it.
struct CameraVertex {
    const SurfaceHit& hit;
    const Material& material;
    const SurfaceBsdf& bsdf;
    Vec3 wo;           ///< toward the previous vertex
    int depth;         ///< 0 at the camera ray's hit
    int nonDelta;      ///< its number among the path's non-delta vertices: 1 for x_1
    float pathLength;  ///< from the camera to here, along the path
};

enum class Walk { Continue, Stop };

template <class Hooks>
void walkCameraPath(const Scene& scene, Ray ray, const SurfaceHit* firstHit, Pcg32& rng,
                    int maxDepth, uint64_t* rays, Hooks& hooks) {
    CameraPathState st;
    st.view.start(ray.d);
    PolarizedChain polar;  // active in polarized scenes only
    polar.start(scene, ray.d);
    float pathLength = 0;
    int nonDelta = 0;
    for (int depth = 0; depth < maxDepth; ++depth) {
        SurfaceHit hit;
        ++*rays;
        if (!cameraPathVertex(scene, ray, depth, firstHit, &hit)) {
            if (polar.active) st.beta *= static_cast<float>(polar.depolarize());
            hooks.escaped(ray, st, nonDelta);
            return;
        }
        pathLength += hit.t;
        const Material& mat = scene.material(hit.materialId);
        if (hit.lightId >= 0)
            hooks.emitter(ray, hit, mat, st, nonDelta,
                          polar.active ? static_cast<float>(polar.emitted(mat, ray.d)) : 1.f);
        if constexpr (Hooks::kStopsAtLastVertex)
            if (depth + 1 >= maxDepth) {
                hooks.truncated();
                return;
            }
        // Built in place: returned wrapped in an optional it cost the path tracer 8 % of its
        // cycles (the variant is copied through memory).
        const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
        if (isAbsorber(bsdf.bsdf)) return;
        const bool delta = bsdf.isDelta();
        const Vec3 wo = -ray.d;
        if (!delta) {
            // A diffuse or glossy vertex depolarizes before anything is estimated there.
            if (polar.active) st.beta *= static_cast<float>(polar.depolarize());
            ++nonDelta;
            if (hooks.nonDeltaVertex(CameraVertex{hit, mat, bsdf, wo, depth, nonDelta, pathLength},
                                     st, rng) == Walk::Stop)
                return;
        }
        const auto next = st.scatter(scene, hit, bsdf, wo, rng);
        if (!next) return;
        if (polar.active && delta) polar.deltaEvent(mat, hit.ng, ray.d, next->d);
        ray = *next;
        if (!st.survivesRoulette(rng)) return;
        if (st.beta.isBlack()) return;
    }
}

}  // namespace imphoton
