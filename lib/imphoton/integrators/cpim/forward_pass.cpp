#include "imphoton/integrators/cpim/forward_pass.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/integrators/quarter_split.h"

namespace imphoton {

namespace {

// Traces a light path to its first non-delta hit: a caustic photon there after at least one
// delta event (if `caustics`; not after a window chain from a light at infinity, whose light
// next-event estimation has), the ray state kept for the continuation (if `keepStates`).
void traceToFirstDiffuse(const Scene& scene, const EmittedPath& path, Pcg32 rng, int maxDepth,
                         bool caustics, bool keepStates, ForwardChunk& out, bool aimed = false) {
    int deltaEvents = 0;
    const Vec3 lineD = path.atInfinity ? path.ray.d : Vec3();
    WindowChain window = windowChainOf(scene, path);
    walkLightPath(
        scene, path, rng, maxDepth, &window, &out.rays,
        [&](const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 d, const Rgb& beta, int) {
            if (bsdf.isDelta()) {
                ++deltaEvents;
                return LightWalk::Scatter;
            }
            if (caustics && deltaEvents > 0 && !window.unbentTo(d))
                out.caustics.add(hit.p, makePhoton(hit, d, beta));
            if (keepStates) out.states.push_back({hit, d, beta, rng, path.ray.o, lineD, aimed});
            return LightWalk::Stop;
        });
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

// Light paths 0..nL-1 of the phase, `trace(i, chunk)` each, in chunks of chunkSize in
// parallel; stops, and throws with the numbers (MapGrowthGuard), once the chunks' records
// pass limitBytes (0: no limit).
template <class Trace>
std::vector<ForwardChunk> traceInChunks(const PhaseContext& ctx, uint64_t nL, uint64_t chunkSize,
                                        double limitBytes, Trace&& trace) {
    const uint64_t nChunks = (nL + chunkSize - 1) / chunkSize;
    std::vector<ForwardChunk> chunks(nChunks);
    MapGrowthGuard guard(limitBytes);
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, nChunks, 1), [&](const auto& r) {
        enableFlushToZero();
        for (uint64_t c = r.begin(); c != r.end() && guard.open(); ++c) {
            const uint64_t end = std::min(nL, (c + 1) * chunkSize);
            for (uint64_t i = c * chunkSize; i < end; ++i) trace(i, chunks[c]);
            guard.add(chunks[c].caustics.bytes() + chunks[c].states.size() * sizeof(ForwardState),
                      end - c * chunkSize);
        }
    });
    guard.check("cpim", ctx.phase, nL);
    return chunks;
}

}  // namespace

std::vector<ForwardChunk> traceAimed(const Scene& scene, const PhaseContext& ctx, uint64_t nL,
                                     uint64_t chunkSize, const ImphotonAim& aim, double bytesUsed) {
    // What the first stream left counts against the maps' memory too.
    const double limit =
        ctx.mapMemoryBytes > 0 ? std::max(1.0, ctx.mapMemoryBytes - bytesUsed) : 0.0;
    return traceInChunks(ctx, nL, chunkSize, limit, [&](uint64_t i, ForwardChunk& out) {
        Pcg32 rng = Pcg32::forPath(ctx.seed, ctx.phase, kGuideStreamOffset + i);
        if (const auto path = aim.emit(scene, rng))
            traceToFirstDiffuse(scene, *path, rng, ctx.maxDepth, false, true, out, true);
    });
}

void weighAgainstAim(std::vector<ForwardChunk>* chunks, const ImphotonAim& aim) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks->size(), 1), [&](const auto& r) {
        for (size_t c = r.begin(); c != r.end(); ++c)
            for (ForwardState& fs : (*chunks)[c].states)
                if (fs.lineD.x != 0.f || fs.lineD.y != 0.f || fs.lineD.z != 0.f)
                    fs.beta *= aim.mainFactor(fs.lineO, fs.lineD);
    });
}

std::vector<ForwardChunk> traceForward(const Scene& scene, const PhaseContext& ctx, uint64_t nL,
                                       uint64_t chunkSize, bool caustics, bool keepStates) {
    const CausticAim aim = CausticAim::of(scene);
    return traceInChunks(ctx, nL, chunkSize, ctx.mapMemoryBytes,
                         [&](uint64_t i, ForwardChunk& out) {
                             traceLightPath(scene, ctx, i, aim, caustics, keepStates, out);
                         });
}

ForwardHalves collectForward(const std::vector<ForwardChunk>& chunks, uint64_t nL,
                             uint64_t chunkSize, PhotonMap* caustics,
                             std::vector<const ForwardState*>* states) {
    ForwardHalves h;
    caustics->clear();
    h.pathsInHalf = forEachChunkByHalf(
        nL, chunkSize,
        [&](uint64_t c) {
            caustics->append(chunks[c].caustics);
            for (const ForwardState& fs : chunks[c].states) states->push_back(&fs);
            h.rays += chunks[c].rays;
        },
        [&] {
            h.causticSplit = static_cast<uint32_t>(caustics->size());
            h.stateSplit = states->size();
        });
    return h;
}

uint64_t mergeAimed(const std::vector<ForwardChunk>& aimed, uint64_t nL, uint64_t chunkSize,
                    std::vector<const ForwardState*>* states, size_t* stateSplit) {
    std::vector<const ForwardState*> half[2];
    half[0].assign(states->begin(), states->begin() + static_cast<std::ptrdiff_t>(*stateSplit));
    half[1].assign(states->begin() + static_cast<std::ptrdiff_t>(*stateSplit), states->end());
    uint64_t rays = 0;
    int h = 0;
    forEachChunkByHalf(
        nL, chunkSize,
        [&](uint64_t c) {
            for (const ForwardState& fs : aimed[c].states) half[h].push_back(&fs);
            rays += aimed[c].rays;
        },
        [&] { h = 1; });
    *stateSplit = half[0].size();
    *states = std::move(half[0]);
    states->insert(states->end(), half[1].begin(), half[1].end());
    return rays;
}

void buildCausticMap(PhotonMap* caustics, Vec3 cameraPosition, const RadiusRule& radii,
                     float causticFactor) {
    float dMin = kInf, dMax = 0.f;
    for (const Vec3& p : caustics->positions()) {
        const float d = length(p - cameraPosition);
        dMin = std::min(dMin, d);
        dMax = std::max(dMax, d);
    }
    if (dMax > 0.f)
        caustics->buildLevels(radii.at(causticFactor, dMin), radii.at(causticFactor, 4.f * dMax));
}

}  // namespace imphoton
