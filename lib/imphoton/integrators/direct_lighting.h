#pragma once
// Next-event estimation with multiple importance sampling, shared by every integrator so
// that all methods compute direct light the same way.
#include "imphoton/core/rng.h"
#include "imphoton/materials/material.h"
#include "imphoton/scene/scene.h"

namespace imphoton {

/// The receiving side's normal at `hit` for light leaving toward wo: the shading normal
/// turned to wo's side (what a light sampler may importance-sample for).
inline Vec3 receiverNormal(const SurfaceHit& hit, Vec3 wo) {
    return dot(hit.ns, wo) >= 0.f ? hit.ns : -hit.ns;
}

/// One light sample for the vertex `hit` with BSDF `bsdf` and outgoing direction wo:
/// light chosen by power, MIS (power heuristic) against BSDF sampling unless the light is
/// a delta light or `misWithBsdf` is false (then weight 1). Lights at infinity are also seen
/// through windows (integrators/window_chain.h). Returns the radiance toward wo (not
/// multiplied by the path throughput). Increments *rays by the shadow rays traced.
Rgb estimateDirect(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 wo,
                   Pcg32& rng, TransportMode mode, bool misWithBsdf, uint64_t* rays);

/// estimateDirect in two halves, so that the shadow rays of neighbouring camera paths can be
/// traced as one packet: prepareDirect draws the same random numbers and does all the work
/// but the visibility test; the light arrives when `shadowRay` is unblocked (or absent).
struct PendingDirect {
    Rgb contribution;              ///< what estimateDirect returns if the light is visible
    std::optional<Ray> shadowRay;  ///< nullopt: nothing to test
    bool any = false;              ///< false: no light, whatever the visibility
    bool throughWindows = false;   ///< a light at infinity in a scene with windows
};
PendingDirect prepareDirect(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                            Vec3 wo, Pcg32& rng, TransportMode mode, bool misWithBsdf);
/// What a prepared sample brings when its shadow ray is blocked: the light through the
/// windows in the way, if any (the shadow ray is traced again, through them).
Rgb directWhenBlocked(const Scene& scene, const PendingDirect& pd, uint64_t* rays);

/// Emitted radiance that `ray` finds: at `hit` when it reached an emitting surface, or from
/// the lights at infinity when it escaped (hit == nullptr). With misWeighted, the ray was
/// BSDF-sampled at prevP with solid-angle pdf bsdfPdf and the result carries the power-heuristic
/// weight against next-event estimation from prevP; otherwise (a camera ray, or a ray after a
/// delta event) the weight is 1. A ray that leaves the scene after a window chain from prevP
/// (window_chain.h) is MIS-weighted too. prevN: prevP's receiverNormal. Not multiplied by the
/// path throughput.
Rgb emissionFound(const Scene& scene, const Ray& ray, const SurfaceHit* hit, bool misWeighted,
                  Vec3 prevP, Vec3 prevN, float bsdfPdf);

/// The lights at infinity that a camera path of delta events only finds, with weight 1: all
/// of them, but the sun when the scene hides its disc and the path is the camera's direct
/// view through windows (CameraPathState::view, transmissions only and unbent: exactly what
/// sun/sun_view.h adds back). The sun's mirror images stay in the image.
inline const std::vector<uint32_t>& infiniteLightsSeenByCamera(const Scene& scene,
                                                               bool directView) {
    return directView ? scene.infiniteLightsSeenDirectly() : scene.infiniteLights();
}
inline Rgb infiniteSeenByCamera(const Scene& scene, Vec3 d, bool directView) {
    Rgb L;
    for (uint32_t li : infiniteLightsSeenByCamera(scene, directView))
        L += infiniteLe(scene.lights()[li], d);
    return L;
}

/// MIS weight for radiance found by BSDF sampling on an emitter or at infinity, given the
/// BSDF pdf of the sampled direction and the light-sampling pdf of the same direction.
inline float bsdfMisWeight(float bsdfPdf, float lightPdf) {
    return powerHeuristic(bsdfPdf, lightPdf);
}

}  // namespace imphoton
