#include "imphoton/integrators/cpim.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <chrono>
#include <limits>

#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/cpim_camera.h"
#include "imphoton/integrators/first_vertex_filter.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/integrators/quarter_split.h"

namespace imphoton {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// A forward ray stopped at its first non-delta hit (step 1), continued in step 5. The
// random stream travels with it, so the continuation is the same path whatever the thread
// that runs it. About 120 bytes.
struct ForwardState {
    SurfaceHit hit;
    Vec3 d;
    Rgb beta;
    Pcg32 rng;
};

struct ForwardChunk {
    PhotonMap caustics;
    std::vector<ForwardState> states;
    uint64_t rays = 0;
};

// Traces a light path to its first non-delta hit: a caustic photon there after at least one
// delta event (if `caustics`; not after a window chain from a light at infinity, whose light
// next-event estimation has), the ray state kept for the continuation (if `keepStates`).
void traceToFirstDiffuse(const Scene& scene, const EmittedPath& path, Pcg32 rng, int maxDepth,
                         bool caustics, bool keepStates, ForwardChunk& out) {
    Ray ray = path.ray;
    Rgb beta = path.beta;
    int deltaEvents = 0;
    WindowChain window = windowChainOf(scene, path);
    for (int depth = 0; depth < maxDepth; ++depth) {
        SurfaceHit hit;
        ++out.rays;
        if (!scene.intersect(ray, &hit)) return;
        const Material& mat = scene.material(hit.materialId);
        const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
        if (isAbsorber(bsdf.bsdf)) return;
        if (!bsdf.isDelta()) {
            if (caustics && deltaEvents > 0 && !window.unbentTo(ray.d))
                out.caustics.add(hit.p, makePhoton(hit, ray.d, beta));
            if (keepStates) out.states.push_back({hit, ray.d, beta, rng});
            return;
        }
        const auto next = scatterLightPath(scene, hit, bsdf, ray.d, beta, rng, &window);
        if (!next) return;
        ++deltaEvents;
        ray = *next;
    }
}

// Light path i of a phase: the scene-wide stream (forward states; caustic photons of local
// lights, or of all when not aiming) and, when aiming, the stream aimed at the delta
// surfaces (caustic photons of lights at infinity; see CausticAim).
void traceLightPath(const Scene& scene, const PhaseContext& ctx, uint64_t i, const CausticAim& aim,
                    bool caustics, bool keepStates, ForwardChunk& out) {
    Pcg32 rng = Pcg32::forPath(ctx.seed, ctx.phase, kLightStreamOffset + i);
    // A path that can leave neither a caustic photon nor a state is not traced, nor even
    // emitted (a sun or sky path while the imphotons are starved and the caustics aimed).
    const bool infiniteUseful = keepStates || (caustics && !aim.on);
    if (caustics || keepStates)
        if (const auto path = emitLightPath(scene, rng, !infiniteUseful)) {
            const bool storeCaustics = caustics && !(aim.on && path->atInfinity);
            traceToFirstDiffuse(scene, *path, rng, ctx.maxDepth, storeCaustics, keepStates, out);
        }
    if (!aim.on || !caustics) return;
    Pcg32 aimed = Pcg32::forPath(ctx.seed, ctx.phase, kCausticStreamOffset + i);
    const auto path = emitLightPath(scene, aimed, aim.center, aim.radius);
    if (path && path->atInfinity)
        traceToFirstDiffuse(scene, *path, aimed, ctx.maxDepth, true, false, out);
}

// A continuation splat's imphoton index carries the light-path half in the top bit.
constexpr uint32_t kLightHalfBit = 1u << 31;

}  // namespace

PhaseStats Cpim::runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) {
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height();
    const uint64_t cameraSamples = static_cast<uint64_t>(w) * h * ctx.samplesPerPixel;
    // A scene builds only the maps it needs (Scene::transport(): caustics and indirect light).
    const bool doCaustics = scene.transport().caustics, doImphotons = scene.transport().indirect;
    const uint64_t nL = !(doCaustics || doImphotons)    ? 0
                        : ctx.photon.lightPathsPerPhase ? ctx.photon.lightPathsPerPhase
                                                        : cameraSamples;
    const double invNL = nL ? 1.0 / static_cast<double>(nL) : 0.0;
    const int mergeDepth = std::max(2, ctx.photon.mergeDepth);
    // Starved imphotons (cpim.h): the camera paths go on past x_k; one phase in kStarvedProbe
    // also stores imphotons and counts their hits, without using them.
    const bool cameraContinues = doImphotons && m_imphotonsStarved;
    const bool probe = cameraContinues && ++m_phasesSinceProbe >= kStarvedProbe;
    if (!cameraContinues || probe) m_phasesSinceProbe = 0;
    const bool storeImphotons = doImphotons && (!cameraContinues || probe);
    PhaseStats st;
    st.cameraContinues = cameraContinues;
    st.lightPaths = nL;
    st.paths = cameraSamples;

    // ---- 1. forward rays to the first non-delta event ----------------------------------
    auto t0 = Clock::now();
    const uint64_t kChunk = lightChunkSize(nL);
    const uint64_t nChunks = (nL + kChunk - 1) / kChunk;
    std::vector<ForwardChunk> chunks(nChunks);
    const CausticAim aim = CausticAim::of(scene);
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, nChunks, 1), [&](const auto& r) {
        enableFlushToZero();
        for (uint64_t c = r.begin(); c != r.end(); ++c)
            for (uint64_t i = c * kChunk; i < std::min(nL, (c + 1) * kChunk); ++i)
                traceLightPath(scene, ctx, i, aim, doCaustics, storeImphotons, chunks[c]);
    });
    st.forwardS = secondsSince(t0);

    // ---- 2. caustic photon map -----------------------------------------------------------
    t0 = Clock::now();
    // Even chunks first: the caustic photons below causticSplit come from the first half of
    // the light paths, and the forward states below stateSplit likewise.
    m_caustics.clear();
    std::vector<const ForwardState*> states;
    uint32_t causticSplit = 0;
    size_t stateSplit = 0;
    const auto pathsInHalf = forEachChunkByHalf(
        nL, kChunk,
        [&](uint64_t c) {
            m_caustics.append(chunks[c].caustics);
            for (const ForwardState& fs : chunks[c].states) states.push_back(&fs);
            st.rays += chunks[c].rays;
        },
        [&] {
            causticSplit = static_cast<uint32_t>(m_caustics.size());
            stateSplit = states.size();
        });
    const double forwardRays = static_cast<double>(st.rays);
    QuarterSplit quarters(w, h, ctx.samplesPerPixel, nL, pathsInHalf);
    const float pixelAngle = std::sqrt(cam.pixelSolidAngle());
    const float scale = progressiveRadiusScale(ctx.phase, ctx.photon.alpha);
    const float rMax = 0.1f * scene.radius();
    const float rMin = 1e-6f * scene.radius();
    const RadiusRule radii{pixelAngle, scale, rMin, rMax};
    {
        // Gather radii follow the camera path length: grids from the radius at the nearest
        // photon's distance from the camera to that at four times the farthest's (paths
        // through mirrors are longer than the straight distance).
        float dMin = kInf, dMax = 0.f;
        for (const Vec3& p : m_caustics.positions()) {
            const float d = length(p - cam.position());
            dMin = std::min(dMin, d);
            dMax = std::max(dMax, d);
        }
        if (dMax > 0.f)
            m_caustics.buildLevels(radii.at(ctx.photon.causticRadiusFactor, dMin),
                                   radii.at(ctx.photon.causticRadiusFactor, 4.f * dMax));
    }
    st.causticPhotons = m_caustics.size();
    st.mapBuildS = secondsSince(t0);

    // ---- 3. backward paths: direct light, caustics, imphotons ----------------------------
    t0 = Clock::now();
    std::vector<CpimRow> rows;
    const std::vector<LightBound> nearLights = nearLightBounds(scene);
    // An imphoton names its filter group by an index below kFilterTargetBit (2^30): a phase
    // of more camera samples than that (16384² pixels at 4 per pixel) is not filtered.
    const bool filter = doImphotons && cameraSamples < kFilterTargetBit;
    const CpimCameraSettings cs{scene,
                                m_caustics,
                                causticSplit,
                                static_cast<double>(nL),
                                radii,
                                ctx.photon.causticRadiusFactor,
                                ctx.photon.imphotonRadiusFactor,
                                filter ? ctx.photon.filterRadiusFactor : 0.f,
                                ctx.maxDepth,
                                mergeDepth,
                                storeImphotons,
                                cameraContinues,
                                nearLights};
    const bool done =
        runCameraPass(scene, ctx, out, rows,
                      [&](const Ray& cameraRay, const SurfaceHit* firstHit, Pcg32& rng,
                          CpimRow& row, size_t pixel, int sample) {
                          row.setMarks();
                          const uint32_t tag =
                              static_cast<uint32_t>(pixel) | ((sample & 1) ? kSampleParityBit : 0u);
                          CpimCameraPath path(cs, rng, row, tag);
                          path.trace(cameraRay, firstHit);
                          if (path.filtered()) {
                              // Dropped (NaN, Inf or negative) before it reaches its group.
                              const Rgb before = path.camera + path.light[0] + path.light[1];
                              if (!isValidSample(path.afterBounce()) || !isValidSample(before))
                                  return Rgb(std::numeric_limits<float>::quiet_NaN());
                              path.commitFilter();
                          }
                          return quarters.addSample(pixel, sample, path.camera, path.light);
                      });
    const bool aborted = !done;
    st.backwardS = secondsSince(t0);
    quarters.finishCameraPass();

    // ---- 4. imphoton map -------------------------------------------------------------------
    t0 = Clock::now();
    m_imphotons.clear();
    m_filter.clear();
    uint64_t gatherCandidates = 0;
    for (CpimRow& ro : rows) {
        st.rays += ro.rays;
        st.cameraCost += static_cast<double>(ro.rays);
        gatherCandidates += ro.gathers.candidates;
        st.lightEvents += ro.gathers.accepted;
        st.droppedSamples += ro.dropped;
        // Filter-group targets are row-local until here.
        const uint32_t offset[2] = {static_cast<uint32_t>(m_filter.list(0).size()),
                                    static_cast<uint32_t>(m_filter.list(1).size())};
        for (size_t i = 0; i < ro.records.size(); ++i) {
            Imphoton rec = ro.records[i];
            if (rec.pixel & kFilterTargetBit) rec.pixel += offset[rec.pixel >> 31];
            m_imphotons.add(ro.spheres[i].first, ro.spheres[i].second, rec);
        }
        m_filter.append(ro.filter);
    }
    rows.clear();
    m_imphotons.build();
    st.imphotons = m_imphotons.size();
    st.mapBytes = m_caustics.bytes() + m_imphotons.bytes();
    st.imphotonBuildS = secondsSince(t0);

    // ---- 5. continue the forward rays into the imphoton spheres ----------------------------
    // Splats are recorded per block of paths and summed in block order, so the result is the
    // same for any number of threads; blocks are processed in waves so that the splat lists
    // stay a few megabytes whatever the phase size.
    t0 = Clock::now();
    double continuationRays = 0;
    // Per imphoton: the flux RGB it gathered from light-path half 0, then from half 1.
    std::vector<std::array<double, 6>> phi(m_imphotons.size(), {0, 0, 0, 0, 0, 0});
    uint64_t splatCandidates = 0, imphotonHits = 0;
    if (m_imphotons.size() > 0 && !aborted) {
        constexpr size_t kBlock = 512, kWave = 16;
        const size_t nBlocks = (states.size() + kBlock - 1) / kBlock;
        for (size_t wave = 0; wave < nBlocks; wave += kWave) {
            const size_t end = std::min<size_t>(nBlocks, wave + kWave);
            // Splat entries: imphoton index, with the light-path half in the top bit.
            std::vector<std::vector<std::pair<uint32_t, Rgb>>> splats(end - wave);
            std::vector<uint64_t> waveRays(end - wave, 0), waveCandidates(end - wave, 0);
            tbb::parallel_for(tbb::blocked_range<size_t>(wave, end, 1), [&](const auto& r) {
                enableFlushToZero();
                for (size_t c = r.begin(); c != r.end(); ++c) {
                    auto& out = splats[c - wave];
                    for (size_t si = c * kBlock; si < std::min(states.size(), (c + 1) * kBlock);
                         ++si) {
                        const ForwardState& fs = *states[si];
                        const uint32_t half = si < stateSplit ? 0u : kLightHalfBit;
                        Pcg32 rng = fs.rng;
                        SurfaceHit hit = fs.hit;
                        Vec3 d = fs.d;
                        Rgb beta = fs.beta;
                        for (int depth = 0; depth < ctx.maxDepth; ++depth) {
                            const Material& mat = scene.material(hit.materialId);
                            const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
                            if (isAbsorber(bsdf.bsdf)) break;
                            if (depth > 0 && !bsdf.isDelta()) {
                                const Vec3 win = -d;
                                const Vec3 ny = normalToward(hit, win);
                                waveCandidates[c - wave] +=
                                    m_imphotons.forEachContaining(hit.p, [&](uint32_t i) {
                                        const Imphoton& rec = m_imphotons.record(i);
                                        const Vec3 ni = decodeOct(rec.ngOct);
                                        if (dot(ni, ny) < 0.9f) return;
                                        const Vec3 w = carryDirection(win, ny, ni);
                                        if (dot(w, ni) <= 0.f) return;
                                        const Material& mi = scene.material(rec.material);
                                        const SurfaceBsdf bi{
                                            mi.bsdfAt(unpackUv(rec.uv16)),
                                            Frame::fromNormal(decodeOct(rec.nsOct))};
                                        const Rgb f =
                                            bi.f(decodeOct(rec.woOct), w, TransportMode::Radiance);
                                        if (f.isBlack()) return;
                                        out.push_back({i | half, rec.weight * f * beta});
                                    });
                            }
                            const auto ray = scatterLightPath(scene, hit, bsdf, d, beta, rng);
                            if (!ray) break;
                            ++waveRays[c - wave];
                            if (!scene.intersect(*ray, &hit)) break;
                            d = ray->d;
                        }
                    }
                }
            });
            for (size_t k = 0; k < splats.size(); ++k) {
                st.rays += waveRays[k];
                imphotonHits += splats[k].size();
                if (probe) continue;  // counted, not used (cpim.h)
                continuationRays += static_cast<double>(waveRays[k]);
                splatCandidates += waveCandidates[k];
                st.lightEvents += splats[k].size();
                for (const auto& [tagged, v] : splats[k]) {
                    double* ph = &phi[tagged & ~kLightHalfBit][3 * (tagged >> 31)];
                    ph[0] += double{v.r};
                    ph[1] += double{v.g};
                    ph[2] += double{v.b};
                }
            }
        }
    }
    // Imphoton weights are per camera sample: a pixel gets 1 / spp of them.
    const float invSpp = 1.f / static_cast<float>(ctx.samplesPerPixel);
    for (uint32_t i = 0; i < phi.size(); ++i) {
        Rgb halves[2];
        for (int l = 0; l < 2; ++l)
            halves[l] = Rgb(static_cast<float>(phi[i][3 * l] * invNL),
                            static_cast<float>(phi[i][3 * l + 1] * invNL),
                            static_cast<float>(phi[i][3 * l + 2] * invNL));
        const Rgb c = halves[0] + halves[1];
        if (!c.isFinite()) continue;
        const uint32_t tagged = m_imphotons.record(i).pixel;
        if (tagged & kFilterTargetBit) {
            m_filter.addLight(static_cast<int>(tagged >> 31), tagged & (kFilterTargetBit - 1),
                              halves);
            continue;
        }
        const size_t pixel = tagged & ~kSampleParityBit;
        out.pixels[pixel] += c * invSpp;
        for (int l = 0; l < 2; ++l)
            quarters.addLightTerm(pixel, static_cast<int>(tagged >> 31), l,
                                  double{halves[l].luminance() * invSpp});
    }
    st.continuationS = secondsSince(t0);
    // Starved: a map of at least kStarvedMinImphotons (fewer may go unhit by chance in an
    // ordinary scene) whose imphotons get fewer than kStarvedHitRate hits each, counted as if
    // there were as many light paths as camera samples (the balance may have made them few).
    if (storeImphotons && !aborted) {
        const double hitRate = static_cast<double>(imphotonHits) * invNL *
                               static_cast<double>(cameraSamples) /
                               std::max<double>(1, static_cast<double>(m_imphotons.size()));
        m_imphotonsStarved =
            m_imphotons.size() >= kStarvedMinImphotons && hitRate < kStarvedHitRate;
    }

    // ---- 6. the phase image: path-space filtering at the first vertex ---------------------
    t0 = Clock::now();
    if (!aborted) {
        const FilterCounts fc = filterFirstVertices(m_filter, ctx.photon.filterRadiusFactor * scale,
                                                    invSpp, out, quarters);
        st.filterSamples = m_filter.samples();
        st.filterGroups = m_filter.groups();
        st.filterBytes = m_filter.bytes() + fc.bytes;
        st.cameraCost += kMapCandidateCost * static_cast<double>(fc.candidates);
    }
    st.filterS = secondsSince(t0);
    st.lightCost = forwardRays + continuationRays +
                   kMapCandidateCost * static_cast<double>(gatherCandidates + splatCandidates);
    out.quarters = aborted ? std::vector<float>() : quarters.take();
    st.aborted = aborted;
    return st;
}

const Method& cpimMethod() {
    static const Method m{
        "cpim",
        "caustic photon map + imphoton map, the paper's method",
        [] { return std::unique_ptr<Integrator>(std::make_unique<Cpim>()); },
        {"light_paths_per_phase", "imphoton_radius_factor", "caustic_radius_factor",
         "filter_radius_factor", "alpha", "merge_depth"},
        true,
        [](const TransportAnalysis& t) {
            const bool any = t.caustics || t.indirect;
            return std::vector<PassInfo>{
                {"forward", any,
                 any ? "light paths to their first non-delta hit"
                     : "skipped: neither caustic nor indirect light"},
                {"caustic_map", t.caustics,
                 t.caustics ? "hits after at least one delta event (" + t.causticsReason + ")"
                            : "skipped: " + t.causticsReason},
                {"backward", true,
                 "direct light by MIS, caustic gathering, imphotons at a later non-delta vertex"},
                {"imphoton_map", t.indirect,
                 t.indirect ? "spheres at the camera vertices, per radius octave (" +
                                  t.indirectReason + ")"
                            : "skipped: " + t.indirectReason},
                {"continuation", t.indirect,
                 t.indirect ? "the forward rays continue and hit the imphoton spheres"
                            : "skipped: no imphoton map"}};
        },
        [](const PhaseStats& s, double) {
            return std::vector<PhaseStat>{{"light_paths", s.lightPaths},
                                          {"caustic_photons", s.causticPhotons},
                                          {"imphotons", s.imphotons},
                                          {"map_bytes", s.mapBytes},
                                          {"filter_samples", s.filterSamples},
                                          {"filter_groups", s.filterGroups},
                                          {"filter_bytes", s.filterBytes},
                                          {"camera_continues", s.cameraContinues},
                                          {"steps.forward_s", s.forwardS},
                                          {"steps.map_build_s", s.mapBuildS},
                                          {"steps.backward_s", s.backwardS},
                                          {"steps.imphoton_build_s", s.imphotonBuildS},
                                          {"steps.continuation_s", s.continuationS},
                                          {"steps.filter_s", s.filterS}};
        }};
    return m;
}

}  // namespace imphoton
