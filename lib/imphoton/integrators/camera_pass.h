#pragma once
// The camera pass every integrator shares: rows in parallel (TBB), each pixel's samples with
// their own random streams derived from (seed, phase, pixel * spp + s) — so the image does not
// depend on the thread count — one jittered camera ray per sample, and the rule that no NaN,
// Inf or negative value reaches the film (such samples are dropped and counted).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <vector>

#include "imphoton/core/rng.h"
#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/integrator.h"

namespace imphoton {

/// Per-row counters; an integrator's row state derives from it. A row type may also define
/// rollback(), called when a sample is dropped, to undo what the sample recorded.
struct CameraRow {
    uint64_t rays = 0, dropped = 0, paths = 0;
};

/// What reaches the film: finite and non-negative (anything else is dropped and counted).
inline bool isValidSample(const Rgb& L) {
    return L.isFinite() && L.r >= 0.f && L.g >= 0.f && L.b >= 0.f;
}

/// Vertex `depth` of a camera path: the camera pass's packet hit at depth 0, a single-ray
/// intersection after that. False when the ray escapes.
inline bool cameraPathVertex(const Scene& scene, const Ray& ray, int depth,
                             const SurfaceHit* firstHit, SurfaceHit* hit) {
    if (depth > 0) return scene.intersect(ray, hit);
    if (!firstHit) return false;
    *hit = *firstHit;
    return true;
}

/// Calls sample(ray, firstHit, rng, row, pixel, s) for every camera sample — firstHit is the
/// camera ray's first surface (nullptr when it escapes), s the sample's index in its pixel —
/// and writes the pixel means into `out`. The camera rays of eight neighbouring samples are
/// intersected as one Embree packet: they are coherent, and the packet traverses the BVH
/// 2.8 times faster per ray than single rays do (BENCHMARKS.md); every later vertex is
/// traced one ray at a time. Returns false when the phase was aborted.
template <class Row, class Sample>
bool runCameraPass(const Scene& scene, const PhaseContext& ctx, PhaseImage& out,
                   std::vector<Row>& rows, Sample&& sample) {
    constexpr int kPacket = EmbreeScene::kPacketSize;
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height(), spp = ctx.samplesPerPixel;
    out.width = w;
    out.height = h;
    out.pixels.assign(static_cast<size_t>(w) * h, Rgb());
    rows.assign(static_cast<size_t>(h), Row{});
    std::atomic<bool> aborted{false};
    const float invSpp = 1.f / static_cast<float>(spp);
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& r) {
        enableFlushToZero();
        std::vector<Rgb> sums(static_cast<size_t>(w));
        for (int y = r.begin(); y != r.end(); ++y) {
            if (ctx.abort && ctx.abort->load(std::memory_order_relaxed)) {
                aborted = true;
                return;
            }
            Row& row = rows[static_cast<size_t>(y)];
            std::fill(sums.begin(), sums.end(), Rgb());
            const size_t rowStart = static_cast<size_t>(y) * w;
            // The row's samples in pixel order, (x, s) flattened to k = x * spp + s.
            const int nSamples = w * spp;
            for (int k0 = 0; k0 < nSamples; k0 += kPacket) {
                const int nb = std::min(kPacket, nSamples - k0);
                Pcg32 rngs[kPacket];
                Ray rays[kPacket];
                int sampleOf[kPacket];  // packet slot -> sample in this batch
                int np = 0;
                for (int j = 0; j < nb; ++j) {
                    const int k = k0 + j, x = k / spp, s = k % spp;
                    rngs[j] = Pcg32::forPath(ctx.seed, ctx.phase,
                                             (rowStart + x) * static_cast<uint64_t>(spp) + s);
                    const float jx = rngs[j].uniform(), jy = rngs[j].uniform();
                    const auto ray =
                        cam.generateRay(static_cast<float>(x) + jx, static_cast<float>(y) + jy);
                    ++row.paths;
                    if (!ray) continue;
                    rays[np] = *ray;
                    sampleOf[np++] = j;
                }
                SurfaceHit hits[kPacket];
                bool found[kPacket];
                scene.intersectPacket(rays, np, hits, found);
                for (int i = 0; i < np; ++i) {
                    const int k = k0 + sampleOf[i], x = k / spp, s = k % spp;
                    const Rgb L = sample(rays[i], found[i] ? &hits[i] : nullptr, rngs[sampleOf[i]],
                                         row, rowStart + x, s);
                    if (!isValidSample(L)) {
                        ++row.dropped;
                        if constexpr (requires { row.rollback(); }) row.rollback();
                        continue;
                    }
                    sums[static_cast<size_t>(x)] += L;
                }
            }
            for (int x = 0; x < w; ++x)
                out.pixels[rowStart + x] = sums[static_cast<size_t>(x)] * invSpp;
        }
    });
    return !aborted;
}

}  // namespace imphoton
