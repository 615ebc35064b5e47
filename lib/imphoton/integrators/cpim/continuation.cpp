#include "imphoton/integrators/cpim/continuation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/cpim/sample_tag.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/maps/oct.h"

namespace imphoton {

namespace {

// One hit of an imphoton: its light, and whether it fell within half the radius.
struct Splat {
    SplatTag tag;
    Rgb v;
    bool inner;
};

// Continues one forward state, appending its imphoton hits (from its second hit on: y_f
// itself is direct light or a caustic photon).
void continueState(const Scene& scene, int maxDepth, const ForwardState& fs, int half,
                   const ImphotonMap& imphotons, std::vector<Splat>* out, uint64_t* rays,
                   uint64_t* candidates) {
    Pcg32 rng = fs.rng;
    walkLightPathFrom(
        scene, fs.hit, fs.d, fs.beta, rng, maxDepth, nullptr, rays,
        [&](const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 d, const Rgb& beta, int depth) {
            if (depth == 0 || bsdf.isDelta()) return LightWalk::Scatter;
            const Vec3 win = -d;
            const Vec3 ny = normalToward(hit, win);
            *candidates += imphotons.forEachContaining(hit.p, [&](uint32_t i, float d2) {
                const Imphoton& rec = imphotons.record(i);
                const Vec3 ni = decodeOct(rec.ngOct);
                if (dot(ni, ny) < 0.9f) return;
                const Vec3 w = carryDirection(win, ny, ni);
                if (dot(w, ni) <= 0.f) return;
                const Material& mi = scene.material(rec.material);
                const SurfaceBsdf bi{mi.bsdfAt(unpackUv(rec.uv16)),
                                     Frame::fromNormal(decodeOct(rec.nsOct))};
                const Rgb f = bi.f(decodeOct(rec.woOct), w, TransportMode::Radiance);
                if (f.isBlack()) return;
                const float r = imphotons.radius(i);
                out->push_back({SplatTag::of(i, half), rec.weight * f * beta, d2 < 0.25f * r * r});
            });
            return LightWalk::Scatter;
        });
}

}  // namespace

Continuation continueForwardRays(const Scene& scene, int maxDepth,
                                 const std::vector<const ForwardState*>& states, size_t stateSplit,
                                 const ImphotonMap& imphotons, bool probe) {
    Continuation c;
    c.phi.assign(imphotons.size(), {});
    constexpr size_t kBlock = 512, kWave = 16;
    const size_t nBlocks = (states.size() + kBlock - 1) / kBlock;
    for (size_t wave = 0; wave < nBlocks; wave += kWave) {
        const size_t end = std::min<size_t>(nBlocks, wave + kWave);
        std::vector<std::vector<Splat>> splats(end - wave);
        std::vector<uint64_t> waveRays(end - wave, 0), waveCandidates(end - wave, 0),
            waveReached(end - wave, 0), waveAimedReached(end - wave, 0);
        tbb::parallel_for(tbb::blocked_range<size_t>(wave, end, 1), [&](const auto& r) {
            enableFlushToZero();
            for (size_t b = r.begin(); b != r.end(); ++b)
                for (size_t si = b * kBlock; si < std::min(states.size(), (b + 1) * kBlock); ++si) {
                    const size_t before = splats[b - wave].size();
                    continueState(scene, maxDepth, *states[si], si < stateSplit ? 0 : 1, imphotons,
                                  &splats[b - wave], &waveRays[b - wave],
                                  &waveCandidates[b - wave]);
                    const bool reached = splats[b - wave].size() > before;
                    waveReached[b - wave] += reached ? 1 : 0;
                    waveAimedReached[b - wave] += reached && states[si]->aimed ? 1 : 0;
                }
        });
        for (size_t k = 0; k < splats.size(); ++k) {
            c.rays += waveRays[k];
            c.hits += splats[k].size();
            c.pathsThatHit += waveReached[k];
            c.aimedPathsThatHit += waveAimedReached[k];
            if (probe) continue;  // counted, not used (cpim.h)
            c.usedRays += static_cast<double>(waveRays[k]);
            c.candidates += waveCandidates[k];
            c.usedHits += splats[k].size();
            for (const auto& [tag, v, inner] : splats[k]) {
                auto& phi = c.phi[tag.imphoton()];
                double* ph = &phi[3 * tag.half()];
                ph[0] += double{v.r};
                ph[1] += double{v.g};
                ph[2] += double{v.b};
                if (!inner) continue;
                phi[Continuation::kInner] += 4.0 * double{v.r};
                phi[Continuation::kInner + 1] += 4.0 * double{v.g};
                phi[Continuation::kInner + 2] += 4.0 * double{v.b};
            }
        }
    }
    return c;
}

void splatImphotons(const Continuation& c, double invNL, float invSpp, const ImphotonMap& imphotons,
                    FilterGroups* filter, PhaseImage* out, QuarterSplit* quarters) {
    for (uint32_t i = 0; i < c.phi.size(); ++i) {
        Rgb halves[2];
        for (int l = 0; l < 2; ++l)
            halves[l] = Rgb(static_cast<float>(c.phi[i][3 * l] * invNL),
                            static_cast<float>(c.phi[i][3 * l + 1] * invNL),
                            static_cast<float>(c.phi[i][3 * l + 2] * invNL));
        const Rgb sum = halves[0] + halves[1];
        if (!sum.isFinite()) continue;
        const Rgb inner(static_cast<float>(c.phi[i][Continuation::kInner] * invNL),
                        static_cast<float>(c.phi[i][Continuation::kInner + 1] * invNL),
                        static_cast<float>(c.phi[i][Continuation::kInner + 2] * invNL));
        const Rgb bias = halfRadiusBias(sum, inner);
        const bool withBias = !out->bias.empty() && bias.isFinite();
        const SampleTag tag = SampleTag::fromBits(imphotons.record(i).pixel);
        if (tag.isGroup()) {
            filter->addLight(tag.parity(), tag.index(), halves);
            if (withBias) {
                const FilterGroup& g = filter->list(tag.parity())[tag.index()];
                if (g.count > 0)
                    out->bias[g.pixel] += (bias * g.modulation).luminance() * (invSpp / g.count);
            }
            continue;
        }
        const size_t pixel = tag.index();
        out->pixels[pixel] += sum * invSpp;
        if (withBias) out->bias[pixel] += bias.luminance() * invSpp;
        for (int l = 0; l < 2; ++l)
            quarters->addLightTerm(pixel, tag.parity(), l, double{halves[l].luminance() * invSpp});
    }
}

}  // namespace imphoton
