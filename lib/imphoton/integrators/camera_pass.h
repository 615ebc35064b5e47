#pragma once
// The camera pass every integrator shares: rows in parallel (TBB), each pixel's samples with
// their own random streams derived from (seed, phase, pixel * spp + s) — so the image does not
// depend on the thread count — one jittered camera ray per sample, and the rule that no NaN,
// Inf or negative value reaches the film (such samples are dropped and counted).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <type_traits>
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

/// Calls sample(ray, rng, row, pixel) -> Rgb — or sample(ray, rng, row, pixel, s) with the
/// sample's index s in the pixel, if it takes one — for every camera sample and writes the
/// pixel means into `out`. Returns false when the phase was aborted.
template <class Row, class Sample>
bool runCameraPass(const Scene& scene, const PhaseContext& ctx, PhaseImage& out,
                   std::vector<Row>& rows, Sample&& sample) {
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height();
    out.width = w;
    out.height = h;
    out.pixels.assign(static_cast<size_t>(w) * h, Rgb());
    rows.assign(static_cast<size_t>(h), Row{});
    std::atomic<bool> aborted{false};
    const float invSpp = 1.f / static_cast<float>(ctx.samplesPerPixel);
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& r) {
        enableFlushToZero();
        for (int y = r.begin(); y != r.end(); ++y) {
            if (ctx.abort && ctx.abort->load(std::memory_order_relaxed)) {
                aborted = true;
                return;
            }
            Row& row = rows[static_cast<size_t>(y)];
            for (int x = 0; x < w; ++x) {
                const size_t pix = static_cast<size_t>(y) * w + x;
                Rgb sum;
                for (int s = 0; s < ctx.samplesPerPixel; ++s) {
                    Pcg32 rng = Pcg32::forPath(
                        ctx.seed, ctx.phase, pix * static_cast<uint64_t>(ctx.samplesPerPixel) + s);
                    const float jx = rng.uniform(), jy = rng.uniform();
                    const auto ray =
                        cam.generateRay(static_cast<float>(x) + jx, static_cast<float>(y) + jy);
                    ++row.paths;
                    if (!ray) continue;
                    Rgb L;
                    if constexpr (std::is_invocable_v<Sample&, const Ray&, Pcg32&, Row&, size_t,
                                                      int>)
                        L = sample(*ray, rng, row, pix, s);
                    else
                        L = sample(*ray, rng, row, pix);
                    if (!isValidSample(L)) {
                        ++row.dropped;
                        if constexpr (requires { row.rollback(); }) row.rollback();
                        continue;
                    }
                    sum += L;
                }
                out.pixels[pix] = sum * invSpp;
            }
        }
    });
    return !aborted;
}

}  // namespace imphoton
