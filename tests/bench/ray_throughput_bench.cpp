// Ray throughput of the path tracer against raw Embree queries on the same scene and the
// same kind of rays (camera rays plus diffuse bounces), with 1 and 2 threads; and bare
// Embree's packets against its single rays on the coherent rays the camera pass packs.
// Build with -DIMPHOTON_BENCH=ON; run build-bench/tests/bench/imphoton_bench.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <memory>

#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/geometry/offset.h"
#include "imphoton/integrators/path_tracer.h"
#include "imphoton/scenefile/scene_file.h"

using namespace imphoton;

namespace {

struct Fixture {
    std::unique_ptr<Scene> scene;
    std::vector<Ray> rays;  // camera rays and one cosine-distributed bounce from each hit
    Fixture() {
        scenefile::SceneFile sf =
            scenefile::loadSceneFile(std::string(IMPHOTON_DATA_DIR) + "/scenes/cornell.json", {});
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

// Every ray of the fixture through bare rtcIntersect1 (no hit point, normal or material).
void castRawRays(const Fixture& f) {
    std::atomic<size_t> hits{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, f.rays.size(), 4096), [&](const auto& r) {
        size_t h = 0;
        RayHit rh;
        for (size_t i = r.begin(); i != r.end(); ++i)
            h += f.scene->embree().intersect(f.rays[i], &rh);
        hits += h;
    });
    benchmark::DoNotOptimize(hits.load());
}

void BM_RawEmbreeIntersect(benchmark::State& state) {
    Fixture& f = fixture();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<size_t>(state.range(0)));
    size_t total = 0;
    for (auto _ : state) {
        castRawRays(f);
        total += f.rays.size();
    }
    state.counters["rays_per_s"] =
        benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsRate);
}

// One path-tracer phase of 4 samples per pixel; returns the rays it cast.
uint64_t pathTracerPhase(const Fixture& f, PathTracer& pt, uint32_t phase, PhaseImage& img) {
    PhaseContext ctx;
    ctx.phase = phase;
    ctx.samplesPerPixel = 4;
    return pt.runPhase(*f.scene, ctx, img).rays;
}

void BM_PathTracerPhase(benchmark::State& state) {
    Fixture& f = fixture();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<size_t>(state.range(0)));
    PathTracer pt;
    PhaseImage img;
    uint64_t rays = 0;
    uint32_t phase = 0;
    for (auto _ : state) rays += pathTracerPhase(f, pt, phase++, img);
    state.counters["rays_per_s"] =
        benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

// Both of the above in alternation, timed separately within every iteration: the ratio of
// their ray rates is then measured on the same machine state (on a shared virtual machine
// the separate benchmarks drift by up to 10 % between their runs).
void BM_PathTracerOverRawEmbree(benchmark::State& state) {
    Fixture& f = fixture();
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           static_cast<size_t>(state.range(0)));
    using Clock = std::chrono::steady_clock;
    PathTracer pt;
    PhaseImage img;
    uint64_t ptRays = 0, rawRays = 0;
    double ptS = 0, rawS = 0;
    uint32_t phase = 0;
    for (auto _ : state) {
        auto t0 = Clock::now();
        castRawRays(f);
        rawS += std::chrono::duration<double>(Clock::now() - t0).count();
        rawRays += f.rays.size();
        t0 = Clock::now();
        ptRays += pathTracerPhase(f, pt, phase++, img);
        ptS += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    state.counters["raw_rays_per_s"] = static_cast<double>(rawRays) / rawS;
    state.counters["pt_rays_per_s"] = static_cast<double>(ptRays) / ptS;
    state.counters["ratio"] =
        (static_cast<double>(ptRays) / ptS) / (static_cast<double>(rawRays) / rawS);
}

// Camera rays alone (4 per pixel, in pixel order), bare Embree: one rtcIntersect1 per ray
// against one rtcIntersect8 per 8 neighbouring rays, alternated inside every iteration.
void BM_CameraRaysPacketOverSingle(benchmark::State& state) {
    Fixture& f = fixture();
    const Camera& cam = f.scene->camera();
    std::vector<Ray> rays;
    Pcg32 rng(2, 1);
    for (int y = 0; y < cam.height(); ++y)
        for (int x = 0; x < cam.width(); ++x)
            for (int s = 0; s < 4; ++s)
                rays.push_back(*cam.generateRay(x + rng.uniform(), y + rng.uniform()));
    using Clock = std::chrono::steady_clock;
    double singleS = 0, packetS = 0;
    size_t hits = 0;
    for (auto _ : state) {
        auto t0 = Clock::now();
        RayHit rh;
        for (const Ray& r : rays) hits += f.scene->embree().intersect(r, &rh);
        singleS += std::chrono::duration<double>(Clock::now() - t0).count();
        t0 = Clock::now();
        RayHit ph[EmbreeScene::kPacketSize];
        for (size_t i = 0; i < rays.size(); i += EmbreeScene::kPacketSize) {
            f.scene->embree().intersectPacket(&rays[i], EmbreeScene::kPacketSize, ph);
            hits += ph[0].geomId != kInvalidId;
        }
        packetS += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    benchmark::DoNotOptimize(hits);
    state.counters["packet_speedup"] = singleS / packetS;
}

// Shadow rays from the camera rays' first hits to points on the lamp, in pixel order:
// rtcOccluded1 per ray against rtcOccluded8 per 8 neighbouring rays.
void BM_ShadowRaysPacketOverSingle(benchmark::State& state) {
    Fixture& f = fixture();
    const Camera& cam = f.scene->camera();
    std::vector<Ray> rays;
    Pcg32 rng(3, 1);
    const Light& lamp = f.scene->lights()[0];
    for (int y = 0; y < cam.height(); ++y)
        for (int x = 0; x < cam.width(); ++x)
            for (int s = 0; s < 4; ++s) {
                const Ray r = *cam.generateRay(x + rng.uniform(), y + rng.uniform());
                SurfaceHit h;
                if (!f.scene->intersect(r, &h)) continue;
                const auto ls = sampleLight(lamp, h.p, {rng.uniform(), rng.uniform()});
                if (!ls) continue;
                Ray sr;
                sr.o = offsetRayOrigin(h.p, h.pError, h.ng, ls->wi);
                const Vec3 d = ls->pLight - sr.o;
                sr.tMax = length(d) * (1.f - 1e-4f);
                sr.d = d / length(d);
                rays.push_back(sr);
            }
    using Clock = std::chrono::steady_clock;
    double singleS = 0, packetS = 0;
    size_t blocked = 0;
    for (auto _ : state) {
        auto t0 = Clock::now();
        for (const Ray& r : rays) blocked += f.scene->embree().occluded(r);
        singleS += std::chrono::duration<double>(Clock::now() - t0).count();
        t0 = Clock::now();
        bool b[EmbreeScene::kPacketSize];
        for (size_t i = 0; i + EmbreeScene::kPacketSize <= rays.size();
             i += EmbreeScene::kPacketSize) {
            f.scene->embree().occludedPacket(&rays[i], EmbreeScene::kPacketSize, b);
            blocked += b[0];
        }
        packetS += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    benchmark::DoNotOptimize(blocked);
    state.counters["packet_speedup"] = singleS / packetS;
}

}  // namespace

BENCHMARK(BM_ShadowRaysPacketOverSingle)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_CameraRaysPacketOverSingle)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_PathTracerOverRawEmbree)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(4)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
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
