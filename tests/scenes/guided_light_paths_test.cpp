// Guided light paths (integrators/cpim/light_guide.h): the spheres hold their imphotons, the
// two streams' balance-heuristic weights add up to the light's flux exactly, and cpim with the
// guide agrees with the path tracer in an open scene whose imphotons only the guide reaches.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/integrators/cpim/light_guide.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"
#include "support/render_region.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

TEST(GuidedLightPaths, SpheresHoldTheirPointsAndALonePointGetsItsOwn) {
    // Two groups 500 m apart and a lone point 900 m off: no sphere may span two of them (a
    // sphere's paths spread over its whole disc), every point lies in a sphere, and the
    // weights are the shares of the points.
    std::vector<Vec3> p;
    std::vector<float> r;
    for (int i = 0; i < 100; ++i) {
        const float t = static_cast<float>(i) * 0.01f;
        p.push_back({t, 0, 0});
        p.push_back({500 + t, 0, 0});
        r.push_back(0.001f);
        r.push_back(0.001f);
    }
    p.push_back({0, 900, 0});
    r.push_back(0.5f);
    const auto spheres = groupIntoSpheres(p, r, 8, 1.f);
    ASSERT_EQ(spheres.size(), 8u);
    double weights = 0;
    int lone = 0;
    for (const auto& s : spheres) {
        weights += s.weight;
        EXPECT_LT(s.radius, 1.f);
        if (s.weight == 1.f / 201.f) {
            ++lone;
            EXPECT_FLOAT_EQ(s.radius, 0.5f);
        }
    }
    EXPECT_EQ(lone, 1);
    EXPECT_NEAR(weights, 1.0, 1e-6);
    for (size_t i = 0; i < p.size(); ++i) {
        int holding = 0;
        for (const auto& s : spheres)
            holding += length(p[i] - s.center) + r[i] <= s.radius * 1.0001f;
        EXPECT_GE(holding, 1) << "point " << i;
    }
}

TEST(GuidedLightPaths, BothStreamsTogetherCarryTheSunsFluxOntoAnyPatch) {
    // A zenith sun of 1e5 lx over the 2 km ground; imphotons on a 40 m square (400, 2 m apart)
    // and a few 350 m off. The flux the two streams' paths carry onto a 100 m x 100 m patch —
    // first stream weighed by mainFactor, second as emitted — must be E A = 1e9 lm whether the
    // patch holds the square's spheres, cuts through them or lies off every sphere. (Counting
    // the first stream in full would add the spheres' share of the patch, 10-20 %.)
    const auto scene = Scene::build(sunlitWallOverGround());
    // Render coordinates put the camera at the origin.
    const Vec3 o = toFloat(scene->origin());
    const float groundZ = -o.z;
    ImphotonMap map;
    for (int i = 0; i < 400; ++i)
        map.add(Vec3(2.f * static_cast<float>(i % 20), 2.f * static_cast<float>(i / 20), 0.f) - o,
                0.01f, Imphoton{});
    for (int i = 0; i < 4; ++i)
        map.add(Vec3(-200.f, 300.f + static_cast<float>(i), 0.f) - o, 0.01f, Imphoton{});
    map.build();
    const ImphotonAim aim = ImphotonAim::of(*scene, map, LightGuide::On);
    EXPECT_FALSE(ImphotonAim::of(*scene, map, LightGuide::Auto).on());
    ASSERT_TRUE(aim.on());
    EXPECT_GT(aim.densityGain(), 1e3);
    struct Patch {
        float x, y;
    };
    for (const Patch patch : {Patch{-30.f, -30.f}, Patch{20.f, -50.f}, Patch{300.f, 300.f}}) {
        auto onPatch = [&](const Ray& ray) {
            if (!(ray.d.z < 0.f)) return false;
            const float t = (groundZ - ray.o.z) / ray.d.z;
            const float x = ray.o.x + t * ray.d.x + o.x, y = ray.o.y + t * ray.d.y + o.y;
            return x >= patch.x && x < patch.x + 100 && y >= patch.y && y < patch.y + 100;
        };
        const int n = 1000000;
        double sum = 0, sum2 = 0, parts[2] = {0, 0};
        for (int i = 0; i < n; ++i) {
            double v = 0;
            Pcg32 a = Pcg32::forPath(7, 0, static_cast<uint64_t>(i));
            if (const auto e = emitLightPath(*scene, a); e && onPatch(e->ray))
                v += double{e->beta.luminance() * aim.mainFactor(e->ray.o, e->ray.d)};
            parts[0] += v / n;
            Pcg32 b = Pcg32::forPath(7, 1, static_cast<uint64_t>(i));
            if (const auto e = aim.emit(*scene, b); e && onPatch(e->ray)) {
                v += double{e->beta.luminance()};
                parts[1] += double{e->beta.luminance()} / n;
            }
            sum += v;
            sum2 += v * v;
        }
        const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
        EXPECT_NEAR(mean, 1e9, 4 * se)
            << "patch at " << patch.x << ", " << patch.y << ": " << parts[0] << " + " << parts[1];
        EXPECT_LT(se, 0.05 * 1e9);
        if (patch.x < 100) {
            EXPECT_GT(parts[1], 0.05 * 1e9);  // the aimed paths carry their part
        }
    }
}

TEST(GuidedLightPaths, CpimAgreesWithThePathTracerWhereOnlyTheGuideReachesTheImphotons) {
    // The sunlit ground before a wall, seen from 3 m: the imphotons lie on the wall. The sun's
    // scene-wide paths reach hardly any of them; aimed ones do, and the imphotons are then used
    // (never starved), with the same luminance as the path tracer's. (At 8 x 8 pixels the
    // imphotons' radii leave a bias of 5 %: 32 x 32.)
    SceneDescription d = sunlitGroundBeforeWall();
    d.camera.width = d.camera.height = 32;
    const RegionResult pt = renderRegion(d, "pt", 32, 16);
    const RegionResult guided =
        renderRegion(d, "cpim", 32, 16, 0, -1, 0, -1, 16384, 1, LightGuide::On);
    EXPECT_LE(std::fabs(guided.mean - pt.mean), 4 * std::hypot(guided.se, pt.se))
        << "cpim " << guided.mean << " +- " << guided.se << ", pt " << pt.mean << " +- " << pt.se;
    uint64_t reached = 0, paths = 0;
    for (const PhaseRecord& p : guided.render.phases) {
        EXPECT_TRUE(p.stats.guide);
        EXPECT_FALSE(p.stats.cameraContinues);
        EXPECT_GT(p.stats.guidedPathsReachingImphotons, 0u);
        // Nearly all the light paths that reach an imphoton are the guide's.
        EXPECT_GT(20 * p.stats.guidedPathsReachingImphotons,
                  19 * p.stats.lightPathsReachingImphotons);
        reached += p.stats.lightPathsReachingImphotons;
        paths += p.stats.lightPaths;
    }
    EXPECT_GT(20 * reached, paths) << reached << " of " << paths;  // more than 5 %
    // Unguided, the scene-wide paths find no imphoton and cpim lets its camera paths go on.
    const RegionResult off =
        renderRegion(d, "cpim", 8, 16, 0, -1, 0, -1, 16384, 1, LightGuide::Off);
    EXPECT_EQ(off.render.phases[0].stats.lightPathsReachingImphotons, 0u);
    EXPECT_FALSE(off.render.phases[0].stats.guide);
    EXPECT_TRUE(off.render.phases[1].stats.cameraContinues);
}
