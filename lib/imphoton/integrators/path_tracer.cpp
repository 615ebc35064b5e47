#include "imphoton/integrators/path_tracer.h"

#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/camera_walk.h"
#include "imphoton/integrators/direct_lighting.h"

namespace imphoton {

namespace {

// The BSDF at a path vertex, built in place (camera_walk.h says why).
SurfaceBsdf surfaceBsdf(const Scene& scene, const SurfaceHit& hit) {
    return {scene.material(hit.materialId).bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
}

// The path tracer's part of the walk (camera_walk.h): every emission it finds, by MIS after a
// non-delta vertex, and next-event estimation at every non-delta vertex.
struct PtHooks {
    static constexpr bool kStopsAtLastVertex = true;
    const Scene& scene;
    const Rgb* firstDirect;  // x_1's direct light when computed ahead (runPhase's packets)
    uint64_t* rays;
    Rgb L{};
    bool wasTruncated = false;

    void escaped(const Ray& ray, const CameraPathState& st, int) {
        const bool mis = !st.lastDelta || st.window.unbentTo(ray.d);
        L += st.beta * (st.cameraChain ? infiniteSeenByCamera(scene, ray.d, st.view.unbentTo(ray.d))
                                       : emissionFound(scene, ray, nullptr, mis, st.prevP, st.prevN,
                                                       st.prevPdf));
    }
    void emitter(const Ray& ray, const SurfaceHit& hit, const Material&, const CameraPathState& st,
                 int, float polarized) {
        L += st.beta *
             (emissionFound(scene, ray, &hit, !st.lastDelta, st.prevP, st.prevN, st.prevPdf) *
              polarized);
    }
    void truncated() { wasTruncated = true; }
    Walk nonDeltaVertex(const CameraVertex& v, const CameraPathState& st, Pcg32& rng) {
        L += st.beta * (v.depth == 0 && firstDirect
                            ? *firstDirect
                            : estimateDirect(scene, v.hit, v.bsdf, v.wo, rng,
                                             TransportMode::Radiance, true, rays));
        return Walk::Continue;
    }
};

}  // namespace

Rgb PathTracer::Li(const Scene& scene, Ray ray, const SurfaceHit* firstHit, const Rgb* firstDirect,
                   Pcg32& rng, int maxDepth, uint64_t* rays, bool* truncated) {
    PtHooks hooks{scene, firstDirect, rays};
    walkCameraPath(scene, ray, firstHit, rng, maxDepth, rays, hooks);
    *truncated = hooks.wasTruncated;
    return hooks.L;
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
