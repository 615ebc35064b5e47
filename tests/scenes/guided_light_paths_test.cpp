// Guided light paths (integrators/cpim/light_guide.h): the spheres hold their imphotons, the
// two streams' balance-heuristic weights add up to the light's flux exactly, cpim with the
// guide agrees with the path tracer in an open scene whose imphotons only the guide reaches,
// and pt and cpim with and without the guide meet that scene's closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "imphoton/integrators/cpim/light_guide.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"
#include "support/render_region.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;
constexpr double kPiD = std::numbers::pi;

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

namespace {

// The view factor from a surface element at p with normal n to a planar polygon in front of
// it, by Lambert's contour formula: F = 1/(2 pi) |sum_i gamma_i n . (r_i x r_i+1) / |r_i x r_i+1||
// with r_i the vectors to the vertices and gamma_i the angle between r_i and r_i+1.
double viewFactorToPolygon(Vec3d p, Vec3d n, const std::vector<Vec3d>& polygon) {
    double sum = 0;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec3d a = polygon[i] - p, b = polygon[(i + 1) % polygon.size()] - p;
        const Vec3d c = cross(a, b);
        const double gamma = std::atan2(length(c), dot(a, b));
        sum += gamma * dot(n, c) / length(c);
    }
    return std::fabs(sum) / (2 * kPiD);
}

}  // namespace

TEST(GuidedLightPaths, TheGroundBeforeASunlitWallHasItsClosedForm) {
    // A zenith sun (E = 1e5 lx) over a 2 km ground (rho_g 0.3) with a 4 m x 3 m wall (rho_w 0.8)
    // standing on it, the ground before the wall seen from 3 m. The wall sees ground over
    // exactly half its hemisphere, so to first order its luminance is uniform,
    // L_w = rho_w rho_g E / (2 pi), and a ground point x before it has
    //     L(x) = rho_g / pi (E + pi L_w F(x)),
    // F(x) its view factor to the wall (Lambert's formula). The wall's part, 2-6 % here, is
    // cpim's imphoton row: light paths sun -> ground -> wall -> imphoton on the wall. The
    // first-order form leaves out the wall relit by the ground it brightens, below 0.3 %.
    SceneDescription d = sunlitGroundBeforeWall();
    d.materials = {Material::diffuse(Rgb(0.3f)), Material::diffuse(Rgb(0.8f))};
    d.objects[1].material = 1;
    d.camera.width = d.camera.height = 32;
    const double E = 1e5, rhoG = 0.3, rhoW = 0.8;
    const double Lw = rhoW * rhoG * E / (2 * kPiD);
    const std::vector<Vec3d> wall = {{-2, 0, 0}, {2, 0, 0}, {2, 0, 3}, {-2, 0, 3}};

    // The pixels whose every corner sees the ground at least 5 cm before the wall, and the
    // closed form at their centres (render coordinates put the camera at the origin).
    const auto scene = Scene::build(d);
    const Vec3d origin = scene->origin();
    auto groundPoint = [&](float x, float y) -> std::optional<Vec3d> {
        const auto ray = scene->camera().generateRay(x, y);
        if (!ray || !(ray->d.z < 0.f)) return std::nullopt;
        const Vec3d o = toDouble(ray->o) + origin, dir = toDouble(ray->d);
        const Vec3d p = o + dir * (-o.z / dir.z);
        if (!(p.y < -0.05)) return std::nullopt;
        return p;
    };
    std::vector<size_t> pixels;
    double closed = 0, wallShare = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const float fx = static_cast<float>(x), fy = static_cast<float>(y);
            if (!groundPoint(fx, fy) || !groundPoint(fx + 1, fy) || !groundPoint(fx, fy + 1) ||
                !groundPoint(fx + 1, fy + 1))
                continue;
            const Vec3d p = *groundPoint(fx + 0.5f, fy + 0.5f);
            const double F = viewFactorToPolygon(p, {0, 0, 1}, wall);
            closed += rhoG / kPiD * (E + kPiD * Lw * F);
            wallShare += kPiD * Lw * F / (E + kPiD * Lw * F);
            pixels.push_back(static_cast<size_t>(y) * 32 + static_cast<size_t>(x));
        }
    ASSERT_GT(pixels.size(), 200u);
    closed /= static_cast<double>(pixels.size());
    wallShare /= static_cast<double>(pixels.size());
    EXPECT_GT(wallShare, 0.02);  // the imphoton row's part: enough to be seen

    for (const auto& [method, guide] :
         {std::pair{"pt", LightGuide::Auto}, std::pair{"cpim", LightGuide::On},
          std::pair{"cpim", LightGuide::Off}}) {
        RenderSettings s;
        s.method = method;
        s.phases = 24;
        s.samplesPerPhase = 16;
        s.photon.guideLightPaths = guide;
        const RegionResult region = renderPixels(*scene, s, pixels);
        const double mean = region.mean, se = region.se;
        const bool guided = guide == LightGuide::On;
        EXPECT_LE(std::fabs(mean - closed), 4 * se + 0.003 * closed)
            << method << (guided ? " guided" : "") << ": " << mean << " +- " << se
            << ", closed form " << closed;
        EXPECT_LT(std::fabs(mean - closed), 0.02 * closed);
        if (guided) {
            for (const PhaseRecord& p : region.render.phases) {
                EXPECT_TRUE(p.stats.guide);
                EXPECT_FALSE(p.stats.cameraContinues);  // the imphotons serve
            }
        }
    }
}
