#include "imphoton/integrators/photon_mapper.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "imphoton/core/stopwatch.h"
#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/camera_walk.h"
#include "imphoton/integrators/direct_lighting.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/integrators/quarter_split.h"
#include "imphoton/integrators/window_chain.h"

namespace imphoton {

namespace {

// Traces one light path and stores a photon at every non-delta hit after the first — but
// not where a light at infinity arrives through a window (next-event estimation's light).
void tracePhotons(const Scene& scene, Pcg32& rng, int maxDepth, PhotonMap& out, uint64_t* rays) {
    auto path = emitLightPath(scene, rng);
    if (!path) return;
    WindowChain window = windowChainOf(scene, *path);
    walkLightPath(
        scene, *path, rng, maxDepth, &window, rays,
        [&](const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 d, const Rgb& beta, int depth) {
            if (!bsdf.isDelta() && depth > 0 && !window.unbentTo(d))
                out.add(hit.p, makePhoton(hit, d, beta));
            return LightWalk::Scatter;
        });
}

struct PmRow : CameraRow {
    GatherCounts gathers;
};

// What a camera sample of pm needs of its phase.
struct PmCamera {
    const Scene& scene;
    const PhotonMap& map;
    uint32_t split;  ///< photons below this index are from light-path half 0
    uint64_t lightPaths;
    RadiusRule radii;
    float radiusFactor;
    int maxDepth;
};

// x_1's direct light the BSDF sample finds (MIS against next-event estimation), through a
// window to a light at infinity too: the BSDF half of that light's MIS, not the photons'
// (window_chain.h).
void addBsdfSampledEmission(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                            Vec3 wo, const Rgb& beta, Pcg32& rng, uint64_t* rays, Rgb* L) {
    const float uc = rng.uniform();
    const Vec2 u{rng.uniform(), rng.uniform()};
    const auto bs = bsdf.sample(wo, uc, u, TransportMode::Radiance);
    if (!bs || !(bs->pdf > 0.f) || bs->f.isBlack()) return;
    const Rgb fb = beta * bs->f * (std::fabs(dot(bs->wi, hit.ns)) / bs->pdf);
    const Ray r2 = scene.spawnRay(hit, bs->wi);
    const Vec3 n = receiverNormal(hit, wo);
    SurfaceHit h2;
    ++*rays;
    const bool escaped = !scene.intersect(r2, &h2);
    *L += fb * emissionFound(scene, r2, escaped ? nullptr : &h2, true, hit.p, n, bs->pdf);
    Vec3 exit;
    if (!escaped && scene.material(h2.materialId).isWindow())
        if (const Rgb T = windowTransmittance(scene, r2, rays, &exit); !T.isBlack())
            *L += fb * T * emissionFound(scene, Ray{r2.o, exit}, nullptr, true, hit.p, n, bs->pdf);
}

// One camera sample's part of the walk (camera_walk.h): E S* to the first non-delta vertex,
// direct light there by MIS, then the photon estimate; the photons of light-path half l go to
// Lp[l], the estimate's bias to bias, the rest to L.
struct PmHooks {
    static constexpr bool kStopsAtLastVertex = false;
    const PmCamera& pc;
    PmRow& row;
    Rgb L{}, Lp[2]{}, bias{};

    void escaped(const Ray& ray, const CameraPathState& st, int) {
        for (uint32_t li : infiniteLightsSeenByCamera(pc.scene, st.view.unbentTo(ray.d)))
            L += st.beta * infiniteLe(pc.scene.lights()[li], ray.d);
    }
    void emitter(const Ray& ray, const SurfaceHit& hit, const Material& mat,
                 const CameraPathState& st, int, float polarized) {
        L += st.beta * (mat.emission(hit.uv, dot(hit.ng, -ray.d)) * polarized);
    }
    Walk nonDeltaVertex(const CameraVertex& v, const CameraPathState& st, Pcg32& rng) {
        const Scene& scene = pc.scene;
        L += st.beta * estimateDirect(scene, v.hit, v.bsdf, v.wo, rng, TransportMode::Radiance,
                                      true, &row.rays);
        addBsdfSampledEmission(scene, v.hit, v.bsdf, v.wo, st.beta, rng, &row.rays, &L);
        if (pc.lightPaths > 0) {
            gatherPhotonsSplit(
                pc.map, v.hit, v.bsdf, v.wo, pc.radii.at(pc.radiusFactor, v.pathLength),
                static_cast<double>(pc.lightPaths), pc.split, Lp, &row.gathers, &bias);
            Lp[0] *= st.beta;
            Lp[1] *= st.beta;
            bias *= st.beta;
        }
        return Walk::Stop;
    }
};

}  // namespace

PhaseStats PhotonMapper::runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) {
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height();
    const uint64_t cameraSamples = static_cast<uint64_t>(w) * h * ctx.samplesPerPixel;
    // No photon can matter when the scene has neither caustic nor indirect paths.
    const bool needPhotons = scene.transport().caustics || scene.transport().indirect;
    const uint64_t nL = !needPhotons                    ? 0
                        : ctx.photon.lightPathsPerPhase ? ctx.photon.lightPathsPerPhase
                                                        : cameraSamples;
    PhaseStats st;
    st.lightPaths = nL;

    // 1. Forward pass: photons from chunks of light paths, appended in a fixed chunk order
    //    (even chunks, then odd: the two halves of the variance split) so that the map, and
    //    so the image, does not depend on the thread count.
    Stopwatch step;
    const uint64_t kChunk = lightChunkSize(nL);
    const uint64_t nChunks = (nL + kChunk - 1) / kChunk;
    std::vector<PhotonMap> chunks(nChunks);
    std::vector<uint64_t> chunkRays(nChunks, 0);
    MapGrowthGuard guard(ctx.mapMemoryBytes);
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, nChunks, 1), [&](const auto& r) {
        enableFlushToZero();
        for (uint64_t c = r.begin(); c != r.end() && guard.open(); ++c) {
            for (uint64_t i = c * kChunk; i < std::min(nL, (c + 1) * kChunk); ++i) {
                Pcg32 rng = Pcg32::forPath(ctx.seed, ctx.phase, kLightStreamOffset + i);
                tracePhotons(scene, rng, ctx.maxDepth, chunks[c], &chunkRays[c]);
            }
            guard.add(chunks[c].bytes(), std::min(nL, (c + 1) * kChunk) - c * kChunk);
        }
    });
    guard.check("pm", ctx.phase, nL);
    m_map.clear();
    uint32_t split = 0;
    const auto pathsInHalf = forEachChunkByHalf(
        nL, kChunk,
        [&](uint64_t c) {
            m_map.append(chunks[c]);
            st.rays += chunkRays[c];
        },
        [&] { split = static_cast<uint32_t>(m_map.size()); });
    chunks.clear();
    st.lightCost = static_cast<double>(st.rays);
    st.forwardS = step.seconds();

    // 2. The map's grid, sized for the typical gather radius of this phase.
    step = Stopwatch();
    const RadiusRule radii = RadiusRule::of(scene, ctx);
    m_map.build(radii.at(ctx.photon.radiusFactor, scene.radius()));
    st.photons = m_map.size();
    st.mapBytes = m_map.bytes();
    st.mapBuildS = step.seconds();

    // 3. Backward pass: E S* to the first non-delta vertex, direct light there by MIS, the
    //    rest from the photon map.
    step = Stopwatch();
    std::vector<PmRow> rows;
    QuarterSplit quarters(w, h, ctx.samplesPerPixel, nL, pathsInHalf);
    const PmCamera pc{scene, m_map, split, nL, radii, ctx.photon.radiusFactor, ctx.maxDepth};
    // The photon estimate's bias, per pixel, where there are photons (PhaseImage::bias).
    out.bias.assign(nL > 0 ? static_cast<size_t>(w) * h : 0, 0.f);
    const float invSpp = 1.f / static_cast<float>(ctx.samplesPerPixel);
    const bool done = runCameraPass(
        scene, ctx, out, rows,
        [&](const Ray& cameraRay, const SurfaceHit* firstHit, Pcg32& rng, PmRow& row, size_t pixel,
            int sample) {
            PmHooks path{pc, row};
            walkCameraPath(scene, cameraRay, firstHit, rng, pc.maxDepth, &row.rays, path);
            const Rgb v = quarters.addSample(pixel, sample, path.L, path.Lp);
            if (nL > 0 && isValidSample(v) && path.bias.isFinite())
                out.bias[pixel] += path.bias.luminance() * invSpp;
            return v;
        });
    for (const PmRow& r : rows) {
        st.rays += r.rays;
        st.cameraCost += static_cast<double>(r.rays);
        st.droppedSamples += r.dropped;
        st.lightCost += kMapCandidateCost * static_cast<double>(r.gathers.candidates);
        st.lightEvents += r.gathers.accepted;
    }
    quarters.finishCameraPass();
    out.quarters = done ? quarters.take() : std::vector<float>();
    st.paths = cameraSamples;
    st.aborted = !done;
    st.backwardS = step.seconds();
    return st;
}

const Method& photonMapperMethod() {
    static const Method m{
        "pm",
        "single photon map, the baseline",
        [] { return std::unique_ptr<Integrator>(std::make_unique<PhotonMapper>()); },
        {"light_paths_per_phase", "radius_factor", "alpha"},
        true,
        [](const TransportAnalysis& t, const PhotonSettings&) {
            const bool any = t.caustics || t.indirect;
            return std::vector<PassInfo>{
                {"forward_photons", any,
                 any ? "photons at every non-delta light-path hit after the first"
                     : "skipped: no caustic (" + t.causticsReason + ") and no indirect light (" +
                           t.indirectReason + ")"},
                {"photon_map", any,
                 any ? "one map for caustic and indirect light" : "skipped: no photons"},
                {"backward", true,
                 "direct light by MIS and the photon estimate at the first non-delta vertex"}};
        },
        [](const PhaseStats& s, double) {
            return std::vector<PhaseStat>{
                {"light_paths", s.lightPaths},      {"photons", s.photons},
                {"map_bytes", s.mapBytes},          {"steps.forward_s", s.forwardS},
                {"steps.map_build_s", s.mapBuildS}, {"steps.backward_s", s.backwardS}};
        }};
    return m;
}

}  // namespace imphoton
