#include "imphoton/integrators/cpim/cpim.h"

#include <chrono>
#include <cmath>

#include "imphoton/core/error.h"
#include "imphoton/core/stopwatch.h"
#include "imphoton/integrators/cpim/continuation.h"
#include "imphoton/integrators/cpim/cpim_camera.h"
#include "imphoton/integrators/cpim/forward_pass.h"
#include "imphoton/integrators/cpim/imphoton_pass.h"
#include "imphoton/integrators/cpim/light_guide.h"
#include "imphoton/integrators/cpim/sample_tag.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/integrators/quarter_split.h"

namespace imphoton {

namespace {

// Whether the guide (light_guide.h) may run, and why; each phase's log says whether it did.
PassInfo guidePass(const TransportAnalysis& t, const PhotonSettings& p) {
    const char* name = "guide";
    if (!t.indirect) return {name, false, "skipped: no imphoton map"};
    if (p.guideLightPaths == LightGuide::Off)
        return {name, false, "skipped: render.guide_light_paths is false"};
    if (!t.lightsAtInfinity) return {name, false, "skipped: no light at infinity (sun, sky)"};
    if (p.guideLightPaths == LightGuide::On)
        return {name, true,
                "sun and sky light paths also aimed at the imphotons' spheres "
                "(render.guide_light_paths is true; phases: guide, guide_density_gain)"};
    return {name, false,
            "skipped: render.guide_light_paths is auto, which leaves it off: in the open "
            "scenes measured, continuing the camera paths past starved imphotons converges "
            "faster than guided light paths reaching them; true turns it on"};
}

// Step 4b: when the guide runs, light paths aimed at the imphotons, merged into the forward
// states (which then point into the chunks returned), the scene-wide ones weighed against them.
std::vector<ForwardChunk> guide(const Scene& scene, const PhaseContext& ctx, uint64_t nL,
                                uint64_t chunk, const ImphotonMap& imphotons,
                                std::vector<ForwardChunk>* chunks,
                                std::vector<const ForwardState*>* states, ForwardHalves* fh,
                                PhaseStats* st) {
    std::vector<ForwardChunk> aimedChunks;
    const ImphotonAim aim = ImphotonAim::of(scene, imphotons, ctx.photon.guideLightPaths);
    st->guide = aim.on();
    st->guideSpheres = aim.spheres().size();
    st->guideDensityGain = aim.densityGain();
    if (!aim.on()) return aimedChunks;
    const double used = static_cast<double>(st->mapBytes + states->size() * sizeof(ForwardState));
    aimedChunks = traceAimed(scene, ctx, nL, chunk, aim, used);
    weighAgainstAim(chunks, aim);
    for (const ForwardChunk& a : aimedChunks) st->guidedLightPaths += a.states.size();
    const uint64_t aimedRays = mergeAimed(aimedChunks, nL, chunk, states, &fh->stateSplit);
    fh->rays += aimedRays;
    st->rays += aimedRays;
    return aimedChunks;
}

}  // namespace

CpimCameraSettings Cpim::cameraSettings(const Scene& scene, const PhaseContext& ctx,
                                        const Plan& plan, const PhotonMap& caustics,
                                        uint32_t causticSplit, const RadiusRule& radii,
                                        const std::vector<LightBound>& nearLights) {
    // An imphoton names its filter group by a SampleTag index: a phase of more camera
    // samples than it holds is not filtered.
    const bool filter = plan.imphotons && plan.cameraSamples < SampleTag::kIndexLimit;
    return {scene,
            caustics,
            causticSplit,
            static_cast<double>(plan.lightPaths),
            radii,
            ctx.photon.causticRadiusFactor,
            ctx.photon.imphotonRadiusFactor,
            filter ? ctx.photon.filterRadiusFactor : 0.f,
            ctx.maxDepth,
            std::max(2, ctx.photon.mergeDepth),
            plan.storeImphotons,
            plan.cameraContinues,
            nearLights};
}

Cpim::Plan Cpim::planPhase(const Scene& scene, const PhaseContext& ctx) {
    Plan p;
    const Camera& cam = scene.camera();
    p.cameraSamples = static_cast<uint64_t>(cam.width()) * cam.height() * ctx.samplesPerPixel;
    // A scene builds only the maps it needs (Scene::transport(): caustics and indirect light).
    p.caustics = scene.transport().caustics;
    p.imphotons = scene.transport().indirect;
    p.lightPaths = !(p.caustics || p.imphotons)    ? 0
                   : ctx.photon.lightPathsPerPhase ? ctx.photon.lightPathsPerPhase
                                                   : p.cameraSamples;
    // Starved imphotons (cpim.h): the camera paths go on past x_k; one phase in kStarvedProbe
    // also stores imphotons and counts their hits, without using them.
    const bool starved = !ctx.carried.empty() && ctx.carried[0] == 1;
    p.cameraContinues = p.imphotons && starved;
    p.probe = p.cameraContinues && ctx.index % kStarvedProbe == 0;
    p.storeImphotons = p.imphotons && (!p.cameraContinues || p.probe);
    return p;
}

std::vector<int64_t> Cpim::carriedAfter(std::vector<int64_t> carried,
                                        const PhaseStats& phase) const {
    if (!phase.imphotonsStored) return carried;
    // Starved when a map of at least kStarvedMinImphotons got fewer than kStarvedHitRate hits
    // each, counted as if there were as many light paths as camera samples (the balance may
    // have made them few); fewer imphotons may go unhit by chance.
    const double invNL = phase.lightPaths ? 1.0 / static_cast<double>(phase.lightPaths) : 0.0;
    const double hitRate = static_cast<double>(phase.imphotonHits) * invNL *
                           static_cast<double>(phase.paths) /
                           std::max<double>(1, static_cast<double>(phase.imphotons));
    return {phase.imphotons >= kStarvedMinImphotons && hitRate < kStarvedHitRate ? 1 : 0};
}

void Cpim::checkCarried(const std::vector<int64_t>& carried) const {
    if (carried.size() != 1 || carried[0] < 0 || carried[0] > 1)
        throw InputError("resume: the saved cpim state is not {starved}");
}

PhaseStats Cpim::runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) {
    const Camera& cam = scene.camera();
    const Plan plan = planPhase(scene, ctx);
    const uint64_t nL = plan.lightPaths;
    PhaseStats st;
    st.cameraContinues = plan.cameraContinues;
    st.lightPaths = nL;
    st.paths = plan.cameraSamples;

    // ---- 1. forward rays to the first non-delta event (forward_pass.h) --------------------
    Stopwatch step;
    const uint64_t chunk = lightChunkSize(nL);
    std::vector<ForwardChunk> chunks =
        traceForward(scene, ctx, nL, chunk, plan.caustics, plan.storeImphotons);
    st.forwardS = step.seconds();

    // ---- 2. caustic photon map (forward_pass.h) -------------------------------------------
    step = Stopwatch();
    std::vector<const ForwardState*> states;
    ForwardHalves fh = collectForward(chunks, nL, chunk, &m_caustics, &states);
    st.rays += fh.rays;
    const RadiusRule radii = RadiusRule::of(scene, ctx);
    buildCausticMap(&m_caustics, cam.position(), radii, ctx.photon.causticRadiusFactor);
    st.causticPhotons = m_caustics.size();
    st.mapBuildS = step.seconds();

    // ---- 3. backward paths: direct light, caustics, imphotons (cpim_camera.h) -------------
    step = Stopwatch();
    QuarterSplit quarters(cam.width(), cam.height(), ctx.samplesPerPixel, nL, fh.pathsInHalf);
    const std::vector<LightBound> nearLights = nearLightBounds(scene);
    const CpimCameraSettings cs =
        cameraSettings(scene, ctx, plan, m_caustics, fh.causticSplit, radii, nearLights);
    std::vector<CpimRow> rows;
    // The density estimates' bias per pixel (PhaseImage::bias), where there are light paths:
    // the caustic gathers' in step 3, the imphotons' in step 5, the filter's in step 6.
    out.bias.assign(nL > 0 ? static_cast<size_t>(cam.width()) * cam.height() : 0, 0.f);
    const bool aborted = !traceCameraPaths(scene, ctx, cs, quarters, out, rows);
    st.backwardS = step.seconds();
    quarters.finishCameraPass();

    // ---- 4. imphoton map (imphoton_pass.h) ------------------------------------------------
    step = Stopwatch();
    const uint64_t gatherCandidates = buildImphotonMap(rows, &m_imphotons, &m_filter, &st);
    st.imphotons = m_imphotons.size();
    st.mapBytes = m_caustics.bytes() + m_imphotons.bytes();
    st.imphotonBuildS = step.seconds();

    // ---- 4b. the guide: light paths aimed at the imphotons (light_guide.h) -----------------
    step = Stopwatch();
    // Kept to the end of step 5: `states` points into them.
    std::vector<ForwardChunk> aimedChunks;
    if (m_imphotons.size() > 0 && !aborted)
        aimedChunks = guide(scene, ctx, nL, chunk, m_imphotons, &chunks, &states, &fh, &st);
    st.guideS = step.seconds();

    // ---- 5. the forward rays continue into the imphoton spheres (continuation.h) ----------
    step = Stopwatch();
    Continuation c;
    if (m_imphotons.size() > 0 && !aborted)
        c = continueForwardRays(scene, ctx.maxDepth, states, fh.stateSplit, m_imphotons,
                                plan.probe);
    else
        c.phi.assign(m_imphotons.size(), {});
    st.rays += c.rays;
    st.lightEvents += c.usedHits;
    const double invNL = nL ? 1.0 / static_cast<double>(nL) : 0.0;
    // Imphoton weights are per camera sample: a pixel gets 1 / spp of them.
    const float invSpp = 1.f / static_cast<float>(ctx.samplesPerPixel);
    splatImphotons(c, invNL, invSpp, m_imphotons, &m_filter, &out, &quarters);
    st.continuationS = step.seconds();
    st.imphotonsStored = plan.storeImphotons && !aborted;
    st.imphotonHits = c.hits;
    st.lightPathsReachingImphotons = c.pathsThatHit;
    st.guidedPathsReachingImphotons = c.aimedPathsThatHit;

    // ---- 6. the phase image: path-space filtering at the first vertex ---------------------
    step = Stopwatch();
    if (!aborted) {
        const FilterCounts fc = filterFirstVertices(
            m_filter, ctx.photon.filterRadiusFactor * radii.scale, invSpp, out, quarters);
        st.filterSamples = m_filter.samples();
        st.filterGroups = m_filter.groups();
        st.filterBytes = m_filter.bytes() + fc.bytes;
        st.cameraCost += kMapCandidateCost * static_cast<double>(fc.candidates);
    }
    st.filterS = step.seconds();
    st.lightCost = static_cast<double>(fh.rays) + c.usedRays +
                   kMapCandidateCost * static_cast<double>(gatherCandidates + c.candidates);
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
         "filter_radius_factor", "alpha", "merge_depth", "guide_light_paths"},
        true,
        [](const TransportAnalysis& t, const PhotonSettings& p) {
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
                guidePass(t, p),
                {"continuation", t.indirect,
                 t.indirect ? "the forward rays continue and hit the imphoton spheres"
                            : "skipped: no imphoton map"}};
        },
        [](const PhaseStats& s, double) {
            return std::vector<PhaseStat>{
                {"light_paths", s.lightPaths},
                {"caustic_photons", s.causticPhotons},
                {"imphotons", s.imphotons},
                {"map_bytes", s.mapBytes},
                {"filter_samples", s.filterSamples},
                {"filter_groups", s.filterGroups},
                {"filter_bytes", s.filterBytes},
                {"camera_continues", s.cameraContinues},
                {"imphoton_hits", s.imphotonHits},
                {"light_paths_reaching_imphotons", s.lightPathsReachingImphotons},
                {"guide", s.guide},
                {"guide_spheres", s.guideSpheres},
                {"guide_density_gain", s.guideDensityGain},
                {"guided_light_paths", s.guidedLightPaths},
                {"guided_paths_reaching_imphotons", s.guidedPathsReachingImphotons},
                {"steps.forward_s", s.forwardS},
                {"steps.map_build_s", s.mapBuildS},
                {"steps.backward_s", s.backwardS},
                {"steps.imphoton_build_s", s.imphotonBuildS},
                {"steps.guide_s", s.guideS},
                {"steps.continuation_s", s.continuationS},
                {"steps.filter_s", s.filterS}};
        }};
    return m;
}

}  // namespace imphoton
