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

/// Up to EmbreeScene::kPacketSize neighbouring camera samples of one row, their camera rays
/// intersected together.
struct CameraBatch {
    static constexpr int kSize = EmbreeScene::kPacketSize;
    int n = 0;  ///< samples with a view (a fisheye's corners have none)
    Ray rays[kSize];
    SurfaceHit hits[kSize];
    bool found[kSize];
    Pcg32 rngs[kSize];
    size_t pixel[kSize];
    int sample[kSize];  ///< index of the sample in its pixel
    const SurfaceHit* firstHit(int i) const { return found[i] ? &hits[i] : nullptr; }
};

/// The camera pass in batches: batch(b, row, L) computes L[i] for every sample of b. The
/// camera rays of a batch are intersected as one Embree packet: they are coherent, and the
/// packet traverses the BVH about three times faster per ray than single rays do
/// (BENCHMARKS.md).
/// Writes the pixel means into `out`; returns false when the phase was aborted.
template <class Row, class Batch>
bool runCameraBatches(const Scene& scene, const PhaseContext& ctx, PhaseImage& out,
                      std::vector<Row>& rows, Batch&& batch) {
    constexpr int kSize = CameraBatch::kSize;
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height(), spp = ctx.samplesPerPixel;
    out.width = w;
    out.height = h;
    out.pixels.assign(static_cast<size_t>(w) * h, Rgb());
    rows.assign(static_cast<size_t>(h), Row{});
    std::atomic<bool> aborted{false};
    const float invSpp = 1.f / static_cast<float>(spp);
    // One task per row (simple_partitioner): a row is ~1000 paths, so task overhead is
    // nothing, and no thread is left with a long run of rows while the other idles at the
    // end of the phase.
    tbb::parallel_for(
        tbb::blocked_range<int>(0, h, 1),
        [&](const tbb::blocked_range<int>& r) {
            enableFlushToZero();
            std::vector<Rgb> sums(static_cast<size_t>(w));
            CameraBatch b;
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
                for (int k0 = 0; k0 < nSamples; k0 += kSize) {
                    b.n = 0;
                    for (int k = k0; k < std::min(k0 + kSize, nSamples); ++k) {
                        const int x = k / spp, s = k % spp;
                        const size_t pix = rowStart + x;
                        Pcg32 rng = Pcg32::forPath(ctx.seed, ctx.phase,
                                                   pix * static_cast<uint64_t>(spp) + s);
                        const float jx = rng.uniform(), jy = rng.uniform();
                        const auto ray =
                            cam.generateRay(static_cast<float>(x) + jx, static_cast<float>(y) + jy);
                        ++row.paths;
                        if (!ray) continue;
                        b.rays[b.n] = *ray;
                        b.rngs[b.n] = rng;
                        b.pixel[b.n] = pix;
                        b.sample[b.n++] = s;
                    }
                    scene.intersectPacket(b.rays, b.n, b.hits, b.found);
                    Rgb L[kSize];
                    batch(b, row, L);
                    for (int i = 0; i < b.n; ++i) {
                        if (!isValidSample(L[i])) {
                            ++row.dropped;
                            continue;
                        }
                        sums[b.pixel[i] - rowStart] += L[i];
                    }
                }
                for (int x = 0; x < w; ++x)
                    out.pixels[rowStart + x] = sums[static_cast<size_t>(x)] * invSpp;
            }
        },
        tbb::simple_partitioner());
    return !aborted;
}

/// The camera pass one sample at a time: sample(ray, firstHit, rng, row, pixel, s) -> Rgb,
/// with firstHit the camera ray's first surface (nullptr when it escapes) and s the sample's
/// index in its pixel; every later vertex is traced one ray at a time. A dropped sample's
/// row.rollback() runs right after it.
template <class Row, class Sample>
bool runCameraPass(const Scene& scene, const PhaseContext& ctx, PhaseImage& out,
                   std::vector<Row>& rows, Sample&& sample) {
    return runCameraBatches(scene, ctx, out, rows, [&](CameraBatch& b, Row& row, Rgb* L) {
        for (int i = 0; i < b.n; ++i) {
            L[i] = sample(b.rays[i], b.firstHit(i), b.rngs[i], row, b.pixel[i], b.sample[i]);
            if constexpr (requires { row.rollback(); })
                if (!isValidSample(L[i])) row.rollback();
        }
    });
}

}  // namespace imphoton
