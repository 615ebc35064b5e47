// Ray packets (camera rays and first-vertex shadow rays traced eight at a time) must change
// nothing but speed: the same surfaces, the same occlusion answers, the same image.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/path_tracer.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

// Triangles (a box of rectangles), an exact sphere (user geometry) and a lamp.
std::unique_ptr<Scene> box() {
    SceneDescription d;
    d.camera.position = {0.5, -1.2, 0.5};
    d.camera.lookAt = {0.5, 0.5, 0.5};
    d.camera.width = 24;
    d.camera.height = 18;
    d.materials = {Material::diffuse(Rgb(0.7f, 0.6f, 0.5f)), Material::emitter(Rgb(50.f))};
    d.objects = {rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, "floor"),
                 rectangle({0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 0, "back"),
                 rectangle({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, "left"),
                 rectangle({0.3, 0.3, 0.99}, {0, 0.4, 0}, {0.4, 0, 0}, 1, "lamp"),
                 sphere({0.5, 0.5, 0.25}, 0.2, 0, "ball")};
    return Scene::build(d);
}

// A point in and around the box, in render coordinates (the camera at the origin).
Vec3 randomPoint(const Scene& scene, Pcg32& rng) {
    const Vec3d world(rng.uniform() * 1.2 - 0.1, rng.uniform() * 1.2 - 0.1,
                      rng.uniform() * 1.2 - 0.1);
    return toFloat(world - scene.origin());
}

}  // namespace

TEST(Packets, FindTheSameSurfacesAsSingleRays) {
    auto scene = box();
    Pcg32 rng(7, 1);
    size_t hits = 0, sphereHits = 0;
    for (int batch = 0; batch < 2000; ++batch) {
        const int n = 1 + batch % EmbreeScene::kPacketSize;  // partial packets too
        Ray rays[EmbreeScene::kPacketSize];
        for (int i = 0; i < n; ++i) {
            rays[i].o = randomPoint(*scene, rng);
            rays[i].d = sampleUniformSphere({rng.uniform(), rng.uniform()});
        }
        SurfaceHit packet[EmbreeScene::kPacketSize];
        bool found[EmbreeScene::kPacketSize];
        scene->intersectPacket(rays, n, packet, found);
        for (int i = 0; i < n; ++i) {
            SurfaceHit single;
            ASSERT_EQ(found[i], scene->intersect(rays[i], &single)) << "batch " << batch;
            if (!found[i]) continue;
            ++hits;
            sphereHits += single.geomId == 4;
            EXPECT_EQ(packet[i].geomId, single.geomId);
            EXPECT_EQ(packet[i].primId, single.primId);
            EXPECT_NEAR(packet[i].t, single.t, 1e-5f * single.t);
            EXPECT_LE(length(packet[i].p - single.p), 1e-5f);
            EXPECT_GT(dot(packet[i].ng, single.ng), 1.f - 1e-6f);
        }
    }
    EXPECT_GT(hits, 4000u);
    EXPECT_GT(sphereHits, 200u);  // the sphere's user-geometry path is exercised
}

TEST(Packets, GiveTheSameOcclusionAnswersAsSingleRays) {
    auto scene = box();
    Pcg32 rng(8, 1);
    size_t blockedCount = 0, total = 0;
    for (int batch = 0; batch < 2000; ++batch) {
        const int n = 1 + batch % EmbreeScene::kPacketSize;
        Ray rays[EmbreeScene::kPacketSize];
        for (int i = 0; i < n; ++i) {
            const Vec3 a = randomPoint(*scene, rng), b = randomPoint(*scene, rng);
            rays[i].o = a;
            rays[i].d = normalize(b - a);
            rays[i].tMax = length(b - a);
        }
        bool blocked[EmbreeScene::kPacketSize];
        scene->embree().occludedPacket(rays, n, blocked);
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(blocked[i], scene->embree().occluded(rays[i])) << "batch " << batch;
            blockedCount += blocked[i];
            ++total;
        }
    }
    // Both answers occur often: the comparison is not between constant results.
    EXPECT_GT(blockedCount, total / 10);
    EXPECT_LT(blockedCount, total * 9 / 10);
}

TEST(Packets, PathTracerImageIsTheOneOfSamplesTracedOneByOne) {
    // The path tracer's batched first-vertex light (shadow rays as one packet) against the
    // same paths each estimated on its own: the random numbers are drawn in the same order,
    // so the images must be bit-identical.
    auto scene = box();
    PhaseContext ctx;
    ctx.seed = 3;
    ctx.samplesPerPixel = 3;  // batches straddle pixels
    PhaseImage batched, single;
    PathTracer pt;
    const PhaseStats st = pt.runPhase(*scene, ctx, batched);
    std::vector<CameraRow> rows;
    runCameraPass(
        *scene, ctx, single, rows,
        [&](const Ray& ray, const SurfaceHit* firstHit, Pcg32& rng, CameraRow& row, size_t, int) {
            bool truncated;
            return PathTracer::Li(*scene, ray, firstHit, nullptr, rng, ctx.maxDepth, &row.rays,
                                  &truncated);
        });
    uint64_t rays = 0;
    for (const CameraRow& r : rows) rays += r.rays;
    EXPECT_EQ(st.rays, rays);
    size_t lit = 0;
    ASSERT_EQ(batched.pixels.size(), single.pixels.size());
    for (size_t i = 0; i < single.pixels.size(); ++i) {
        EXPECT_EQ(batched.pixels[i].r, single.pixels[i].r) << "pixel " << i;
        EXPECT_EQ(batched.pixels[i].g, single.pixels[i].g) << "pixel " << i;
        EXPECT_EQ(batched.pixels[i].b, single.pixels[i].b) << "pixel " << i;
        lit += single.pixels[i].luminance() > 0.f;
    }
    EXPECT_GT(lit, single.pixels.size() / 2);
}
