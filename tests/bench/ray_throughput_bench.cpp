// Ray throughput of the path tracer against raw Embree queries on the same scene and the
// same kind of rays (camera rays plus diffuse bounces), with 1 and 2 threads.
// Build with -DIMPHOTON_BENCH=ON; run build-bench/tests/bench/imphoton_bench.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <memory>

#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/integrators/path_tracer.h"
#include "imphoton/io/scene_json.h"

using namespace imphoton;

namespace {

struct Fixture {
    std::unique_ptr<Scene> scene;
    std::vector<Ray> rays;  // camera rays and one cosine-distributed bounce from each hit
    Fixture() {
        io::SceneFile sf =
            io::loadSceneFile(std::string(IMPHOTON_DATA_DIR) + "/scenes/cornell.json", {});
        sf.scene.camera.width = sf.scene.camera.height = 256;
        scene = Scene::build(sf.scene);
        const Camera& cam = scene->camera();
        Pcg32 rng(1, 1);
        for (int y = 0; y < cam.height(); ++y)
            for (int x = 0; x < cam.width(); ++x)
                for (int s = 0; s < 4; ++s) {
                    const Ray r = *cam.generateRay(x + rng.uniform(), y + rng.uniform());
                    rays.push_back(r);
                    SurfaceHit h;
                    if (!scene->intersect(r, &h)) continue;
                    const Frame f = Frame::fromNormal(faceForward(h.ng, -r.d));
                    rays.push_back(scene->spawnRay(
                        h, f.toWorld(sampleCosineHemisphere({rng.uniform(), rng.uniform()}))));
                }
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void BM_RawEmbreeIntersect(benchmark::State& state) {
    Fixture& f = fixture();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<size_t>(state.range(0)));
    size_t total = 0;
    for (auto _ : state) {
        std::atomic<size_t> hits{0};
        tbb::parallel_for(tbb::blocked_range<size_t>(0, f.rays.size(), 4096), [&](const auto& r) {
            size_t h = 0;
            RayHit rh;  // bare rtcIntersect1: no hit point, normal or material lookup
            for (size_t i = r.begin(); i != r.end(); ++i)
                h += f.scene->embree().intersect(f.rays[i], &rh);
            hits += h;
        });
        benchmark::DoNotOptimize(hits.load());
        total += f.rays.size();
    }
    state.counters["rays_per_s"] =
        benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

void BM_PathTracerPhase(benchmark::State& state) {
    Fixture& f = fixture();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<size_t>(state.range(0)));
    PathTracer pt;
    PhaseImage img;
    uint64_t rays = 0;
    uint32_t phase = 0;
    for (auto _ : state) {
        PhaseContext ctx;
        ctx.phase = phase++;
        ctx.samplesPerPixel = 4;
        rays += pt.runPhase(*f.scene, ctx, img).rays;
    }
    state.counters["rays_per_s"] =
        benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_RawEmbreeIntersect)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PathTracerPhase)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
