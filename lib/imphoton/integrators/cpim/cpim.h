#pragma once
// The paper's method: bidirectional ray tracing with a caustic photon map and an imphoton
// map (Cpim), in phases of six steps (the paper's section 3; docs/architecture.md), one file
// of this folder per step (forward_pass, cpim_camera, imphoton_pass, continuation,
// first_vertex_filter; sample_tag.h holds the tags they hand each other):
//   1. forward rays from the lights, traced through delta events to the first non-delta
//      hit y_f; their states there are kept;
//   2. caustic photons = those hits y_f reached after at least one delta event; grid built;
//   3. backward paths with direct light by MIS and caustic gathering at every non-delta
//      vertex, storing an imphoton at the k-th non-delta vertex x_k (k >= 2, chosen per path
//      by the depth rule of cpim_camera.h: BSDF shape and distance to the lights);
//   4. the imphoton map's grids;
//   5. the kept forward rays continue; every non-delta hit after y_f that falls inside an
//      imphoton sphere adds to that imphoton's pixel;
//   6. the phase image, filtered at the first vertex: the light each sample found through its
//      first bounce is averaged with that of nearby samples on the same surface
//      (first_vertex_filter.h); the render loop accumulates the phases and estimates the
//      error.
//
// Path-space partition (Heckbert notation, light on the left; x_1..x_k are the non-delta
// camera vertices, S* the delta vertices between them):
//   E S* L                          the camera's delta chain hits an emitter: weight 1
//   L D_xi S* ... E, i <= k         direct light at x_i: NEE + BSDF sampling with MIS for
//                                   i < k; NEE alone (weight 1) at x_k, where the camera
//                                   path stops
//   L S+ D_xi S* ... E, i <= k      the caustic map at x_i (so emitters reached from a
//                                   non-delta camera vertex through delta vertices count 0)
//   L S* D (S|D)* D_xk S* ... E     imphotons at x_k, hit by the continued forward rays
//                                   (light vertices after y_f only; y_f itself is direct
//                                   light or a caustic photon)
// Every path with at least one non-delta vertex falls in exactly one row: nothing is
// counted twice, nothing is missed. Paths whose camera sub-path ends before x_k (roulette,
// escape) are unbiasedly accounted by the rows they reached.
//
// Starved imphotons: where the light paths cannot find the imphotons (an open scene whose
// sun and sky paths spread over a kilometre-wide disc: the HUD scene's imphotons got no hit
// in any phase), the imphoton row's estimate is zero with near certainty — unbiased, but
// its light is missing from every image one can afford. After a phase whose imphotons
// received nothing, the following phases (from the next plan block on: render/renderer.h
// planBlockEnd) store none and their camera paths go on past x_k
// instead, direct light by MIS at every non-delta vertex as the path tracer does (the rows
// above without the imphoton row, with k unbounded: again a complete partition). The
// phases whose index is a multiple of kStarvedProbe also store imphotons and traces the forward
// states into them, but only count their hits: their light is the continued camera paths' in those
// phases too. The choice rests on earlier phases only, so each phase stays an unbiased estimate;
// the log's `camera_continues` marks such phases.
#include <vector>

#include "imphoton/integrators/cpim/cpim_camera.h"
#include "imphoton/integrators/cpim/first_vertex_filter.h"
#include "imphoton/integrators/method.h"
#include "imphoton/maps/imphoton_map.h"
#include "imphoton/maps/photon_map.h"

namespace imphoton {

class Cpim final : public Integrator {
  public:
    PhaseStats runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) override;
    /// The starved-imphoton state: {1 starved, 0 not}, judged by the last phase that stored
    /// imphotons.
    std::vector<int64_t> initialCarried() const override { return {0}; }
    std::vector<int64_t> carriedAfter(std::vector<int64_t> carried,
                                      const PhaseStats& phase) const override;
    void checkCarried(const std::vector<int64_t>& carried) const override;

    /// While starved, the phases whose index in the run is a multiple of this try the
    /// imphoton map.
    static constexpr int kStarvedProbe = 16;
    static constexpr size_t kStarvedMinImphotons = 64;
    /// Fewer hits than this per imphoton and N_E light paths: starved. (The glass sphere gets
    /// about 1, the Cornell box 4.5, the mirror room 25; the HUD's probes 0.02 — a rare-event
    /// estimate that would spike the image's error whenever it is used.)
    static constexpr double kStarvedHitRate = 0.1;

  private:
    /// What this phase traces and stores (from the scene and the starved-imphoton state).
    struct Plan {
        uint64_t cameraSamples = 0, lightPaths = 0;
        bool caustics = false, imphotons = false;
        bool cameraContinues = false, probe = false, storeImphotons = false;
    };
    static Plan planPhase(const Scene& scene, const PhaseContext& ctx);
    /// What step 3's camera paths need of the phase.
    static CpimCameraSettings cameraSettings(const Scene& scene, const PhaseContext& ctx,
                                             const Plan& plan, const PhotonMap& caustics,
                                             uint32_t causticSplit, const RadiusRule& radii,
                                             const std::vector<LightBound>& nearLights);
    PhotonMap m_caustics;
    ImphotonMap m_imphotons;
    FilterGroups m_filter;
};

/// cpim as the method registry lists it.
const Method& cpimMethod();

}  // namespace imphoton
