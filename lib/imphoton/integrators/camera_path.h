#pragma once
// The scattering step every camera path shares (pt, pm, cpim), with the bookkeeping that the
// path-space partition needs written once: the throughput, the product of squared relative
// IORs (for Russian roulette), the last non-delta vertex and its BSDF pdf (the MIS weight of
// emission found after it) and the window chain toward a light at infinity (window_chain.h).
#include <algorithm>
#include <cmath>
#include <optional>

#include "imphoton/core/rng.h"
#include "imphoton/integrators/direct_lighting.h"
#include "imphoton/integrators/window_chain.h"

namespace imphoton {

struct CameraPathState {
    Rgb beta{1.f};
    float etaScale = 1.f;
    /// The last scattering was delta; the camera ray counts as one (no MIS on what it sees).
    bool lastDelta = true;
    /// Only delta events since the camera: what the path finds at infinity it finds with
    /// weight 1 (infiniteSeenByCamera).
    bool cameraChain = true;
    /// The camera's direct view through windows: open while the camera path has only crossed
    /// delta transmissions (start it with the camera ray's direction).
    WindowChain view;
    float prevPdf = 0.f;  ///< BSDF pdf (solid angle) at prevP of the direction sampled there
    Vec3 prevP;           ///< the last non-delta vertex
    Vec3 prevN;           ///< its receiverNormal (direct_lighting.h)
    WindowChain window;
    /// Non-delta vertices scattered from so far (survivesRoulette() counts them).
    int scatterings = 0;

    /// Samples the BSDF at `hit` (radiance mode; wo toward the previous vertex; draws uc then
    /// u from rng), multiplies beta by f |cos| / pdf and keeps the bookkeeping; the next ray,
    /// or nothing when the sample ends the path.
    std::optional<Ray> scatter(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                               Vec3 wo, Pcg32& rng) {
        const float uc = rng.uniform();
        const Vec2 u{rng.uniform(), rng.uniform()};
        const auto bs = bsdf.sample(wo, uc, u, TransportMode::Radiance);
        if (!bs || bs->pdf <= 0.f || bs->f.isBlack()) return std::nullopt;
        if (!bsdf.isDelta()) ++scatterings;
        beta *= bs->f * (std::fabs(dot(bs->wi, hit.ns)) / bs->pdf);
        if (bs->transmission) etaScale *= bs->etaRel * bs->etaRel;
        lastDelta = bs->delta;
        if (!bs->delta) {
            cameraChain = false;
            view.stop();
            window.start(bs->wi);
            prevPdf = bs->pdf;
            prevP = hit.p;
            prevN = receiverNormal(hit, wo);
        } else {
            window.deltaEvent(bs->transmission && bsdf.isDelta());
            view.deltaEvent(bs->transmission && bsdf.isDelta());
        }
        return scene.spawnRay(hit, bs->wi);
    }

    /// Russian roulette, played after scatter() from the third non-delta vertex on: the path
    /// goes on with probability min(1, max throughput x etaScale), its throughput divided by
    /// that. etaScale, the product of squared relative IORs of the transmissions so far, keeps
    /// paths inside glass alive (their radiance throughput is scaled by it). Delta vertices are
    /// not counted: a camera behind a windshield or a mirror would otherwise play at its first
    /// diffuse vertex, and the BSDF-sampled rays that find the sky there — half of that
    /// vertex's direct light by MIS — would be cut, most of them on a dark surface (measured:
    /// 2.6x the per-sample variance on the head-up display's road). Playing it instead at each
    /// vertex before it scatters, so that no such ray is ever cut, cost the Cornell box 16 %
    /// (BENCHMARKS.md). False when the path ends.
    bool survivesRoulette(Pcg32& rng) {
        if (scatterings < 3) return true;
        const float m = beta.maxComponent() * etaScale;
        if (m >= 1.f) return true;
        const float q = std::max(0.f, m);
        if (rng.uniform() >= q) return false;
        beta *= 1.f / q;
        return true;
    }
};

}  // namespace imphoton
