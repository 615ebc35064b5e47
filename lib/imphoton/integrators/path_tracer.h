#pragma once
// The reference: unidirectional path tracing with next-event estimation and BSDF sampling
// combined by MIS (power heuristic) at every non-delta vertex. Covers all paths L (S|D)* E;
// caustics (L S+ D E) come only from BSDF sampling hitting the light, so they converge
// slowly — which is what the photon methods are for.
//
// Russian roulette (pbrt-v4 rule) from the third non-delta vertex: survive with probability
// min(1, max(beta) * etaScale), divide by it; etaScale undoes the (n_o/n_i)^2 radiance
// scaling of refraction so that paths inside glass are not cut. A closed enclosure of reflectance
// 0.99 then keeps beta near 1 and paths average ~100 vertices with no truncation bias; maxDepth is
// only a safety net, and paths that reach it are counted.
#include "imphoton/core/rng.h"
#include "imphoton/integrators/method.h"

namespace imphoton {

class PathTracer final : public Integrator {
  public:
    PhaseStats runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) override;

    /// Radiance along one camera ray whose first hit is known (nullptr: it escapes). With
    /// firstDirect, the next-event estimate at that hit has been made already (its random
    /// numbers drawn from rng) and is not made again.
    static Rgb Li(const Scene& scene, Ray ray, const SurfaceHit* firstHit, const Rgb* firstDirect,
                  Pcg32& rng, int maxDepth, uint64_t* rays, bool* truncated);
};

/// The path tracer as the method registry lists it.
const Method& pathTracerMethod();

}  // namespace imphoton
