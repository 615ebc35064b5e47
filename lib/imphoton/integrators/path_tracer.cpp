#include "imphoton/integrators/path_tracer.h"

#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/camera_path.h"
#include "imphoton/integrators/direct_lighting.h"
#include "imphoton/integrators/polarized_chain.h"
#include "imphoton/integrators/window_chain.h"

namespace imphoton {

namespace {

// The BSDF at a path vertex. Built in place by the caller: returning it wrapped in an
// optional cost 8 % of the path tracer's cycles (the variant is copied through memory).
SurfaceBsdf surfaceBsdf(const Scene& scene, const SurfaceHit& hit) {
    return {scene.material(hit.materialId).bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
}

}  // namespace

Rgb PathTracer::Li(const Scene& scene, Ray ray, const SurfaceHit* firstHit, const Rgb* firstDirect,
                   Pcg32& rng, int maxDepth, uint64_t* rays, bool* truncated) {
    Rgb L;
    CameraPathState st;
    st.view.start(ray.d);
    // Polarization along the path's specular chains, in polarized scenes only.
    PolarizedChain chain;
    PolarizedChain* polar = nullptr;
    if (scene.transport().polarized) {
        chain.start(scene, ray.d);
        polar = &chain;
    }
    const Rgb& beta = st.beta;
    *truncated = false;

    for (int depth = 0;; ++depth) {
        SurfaceHit hit;
        ++*rays;
        if (!cameraPathVertex(scene, ray, depth, firstHit, &hit)) {
            const bool mis = !st.lastDelta || st.window.unbentTo(ray.d);
            Rgb e = st.cameraChain
                        ? infiniteSeenByCamera(scene, ray.d, st.view.unbentTo(ray.d))
                        : emissionFound(scene, ray, nullptr, mis, st.prevP, st.prevN, st.prevPdf);
            if (polar) e *= static_cast<float>(polar->depolarize());
            L += beta * e;
            break;
        }
        const Vec3 wo = -ray.d;

        // Emission seen by this ray.
        if (hit.lightId >= 0) {
            Rgb e = emissionFound(scene, ray, &hit, !st.lastDelta, st.prevP, st.prevN, st.prevPdf);
            if (polar)
                e *= static_cast<float>(polar->emitted(scene.material(hit.materialId), ray.d));
            L += beta * e;
        }
        if (depth + 1 >= maxDepth) {
            *truncated = true;
            break;
        }
        const SurfaceBsdf bsdf = surfaceBsdf(scene, hit);
        if (isAbsorber(bsdf.bsdf)) break;
        // A diffuse or glossy vertex depolarizes before its direct light is estimated.
        if (polar && !bsdf.isDelta()) st.beta *= static_cast<float>(polar->depolarize());
        if (!bsdf.isDelta())
            L += beta * (depth == 0 && firstDirect
                             ? *firstDirect
                             : estimateDirect(scene, hit, bsdf, wo, rng, TransportMode::Radiance,
                                              true, rays));

        const auto next = st.scatter(scene, hit, bsdf, wo, rng);
        if (!next) break;
        if (polar && bsdf.isDelta())  // the non-delta events depolarized above
            polar->deltaEvent(scene.material(hit.materialId), hit.ng, ray.d, next->d);
        ray = *next;
        if (!st.survivesRoulette(rng)) break;
        if (beta.isBlack()) break;
    }
    return L;
}

PhaseStats PathTracer::runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) {
    struct Row : CameraRow {
        uint64_t truncated = 0;
    };
    std::vector<Row> rows;
    const bool done =
        runCameraBatches(scene, ctx, out, rows, [&](CameraBatch& b, Row& row, Rgb* L) {
            // Direct light at the batch's first vertices, computed ahead of the rest of each path
            // so that its shadow rays — neighbouring points toward the same lamps, coherent
            // enough for a packet about twice as fast (BENCHMARKS.md) — go out together. The random
            // numbers are drawn in the same order as in Li, so the image is unchanged.
            constexpr int kSize = CameraBatch::kSize;
            PendingDirect direct[kSize];
            bool firstDirect[kSize] = {};
            Ray shadow[kSize];
            int shadowOf[kSize], ns = 0;
            for (int i = 0; i < b.n; ++i) {
                const SurfaceHit* hit = b.firstHit(i);
                // Li's tests for next-event estimation at depth 0.
                if (!hit || ctx.maxDepth <= 1) continue;
                const SurfaceBsdf bsdf = surfaceBsdf(scene, *hit);
                if (isAbsorber(bsdf.bsdf) || bsdf.isDelta()) continue;
                firstDirect[i] = true;
                direct[i] = prepareDirect(scene, *hit, bsdf, -b.rays[i].d, b.rngs[i],
                                          TransportMode::Radiance, true);
                row.rays += direct[i].any;
                if (direct[i].any && direct[i].shadowRay) {
                    shadow[ns] = *direct[i].shadowRay;
                    shadowOf[ns++] = i;
                }
            }
            bool blocked[kSize];
            scene.embree().occludedPacket(shadow, ns, blocked);
            for (int k = 0; k < ns; ++k)
                if (blocked[k]) {
                    PendingDirect& pd = direct[shadowOf[k]];
                    pd.contribution = directWhenBlocked(scene, pd, &row.rays);
                }
            for (int i = 0; i < b.n; ++i) {
                const Rgb Ld = direct[i].any ? direct[i].contribution : Rgb();
                bool truncated;
                L[i] = Li(scene, b.rays[i], b.firstHit(i), firstDirect[i] ? &Ld : nullptr,
                          b.rngs[i], ctx.maxDepth, &row.rays, &truncated);
                row.truncated += truncated;
            }
        });
    PhaseStats st;
    for (const Row& r : rows) {
        st.paths += r.paths;
        st.rays += r.rays;
        st.droppedSamples += r.dropped;
        st.truncatedPaths += r.truncated;
    }
    st.aborted = !done;
    return st;
}

const Method& pathTracerMethod() {
    static const Method m{
        "pt",
        "path tracer, the reference",
        [] { return std::unique_ptr<Integrator>(std::make_unique<PathTracer>()); },
        {},
        false,
        [](const TransportAnalysis& t, const PhotonSettings&) {
            return std::vector<PassInfo>{
                {"path_tracing", true, "next-event estimation and BSDF sampling with MIS"},
                {"caustic_map", false,
                 "not part of path tracing (caustics: " + t.causticsReason + ")"},
                {"imphoton_map", false,
                 "not part of path tracing (indirect light: " + t.indirectReason + ")"}};
        },
        // The whole phase is the camera pass.
        [](const PhaseStats&, double phaseTimeS) {
            return std::vector<PhaseStat>{{"steps.backward_s", phaseTimeS}};
        }};
    return m;
}

}  // namespace imphoton
