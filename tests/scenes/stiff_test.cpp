// Stiff and extreme cases (issue 8): each must give a finite result that converges to the
// closed form (or, where there is none, agrees between methods) — no NaN, no Inf, no hang.
// Tolerances come from the scatter of the per-phase region means, as in `imphoton validate`.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "imphoton/core/student_t.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"
#include "support/render_region.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;
constexpr double kPiD = std::numbers::pi;

namespace {

void expectFiniteImage(const RenderResult& r) {
    EXPECT_EQ(r.droppedSamples, 0u);
    for (size_t i = 0; i < static_cast<size_t>(r.film.width()) * r.film.height(); ++i) {
        ASSERT_TRUE(std::isfinite(r.film.meanY(i))) << "pixel " << i;
        ASSERT_GE(r.film.meanY(i), 0.0) << "pixel " << i;
    }
}

void expectClose(const RegionResult& r, double exact, double floorRel = 1e-6) {
    expectFiniteImage(r.render);
    EXPECT_LE(std::fabs(r.mean - exact), 4 * r.se + floorRel * std::fabs(exact))
        << "computed " << r.mean << " +- " << r.se << ", exact " << exact;
}

ObjectDesc floorPlane(uint32_t material, double half = 50) {
    return rectangle({-half, -half, 0}, {2 * half, 0, 0}, {0, 2 * half, 0}, material, "floor");
}

// A zenith sun of 100 klx through a square glass pane (5 mm, index ior) 2 m above a 0.6 m
// diffuse patch (rho 0.5), over an absorbing ground; the camera, under the pane, sees
// +-0.18 m of the patch.
SceneDescription sunThroughPane(double paneSide, float ior, double groundHalf) {
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f)), Material::dielectric(ior), Material::absorber()};
    ObjectDesc pane;
    pane.name = "pane";
    pane.mesh = makeBox({0, 0, 2.0025}, {paneSide, paneSide, 0.005}, 0);
    pane.material = 1;
    pane.convex = true;
    d.objects = {rectangle({-0.3, -0.3, 0}, {0.6, 0, 0}, {0, 0.6, 0}, 0, "patch"), pane,
                 rectangle({-groundHalf, -groundHalf, -1}, {2 * groundHalf, 0, 0},
                           {0, 2 * groundHalf, 0}, 2, "ground")};
    d.lights = {sun({0, 0, 1}, 1e5)};
    d.camera = lookDown({0, 0, 1}, 20, 8, 8);
    return d;
}

class Stiff : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(Stiff, ReflectanceOf0999ConvergesToTheFurnaceValue) {
    // A closed sphere, every point emitting 1 cd/m² and reflecting 99.9 %: L = 1 / (1 - rho)
    // = 1000 after paths of a thousand bounces on average (Russian roulette must not bias).
    SceneDescription d;
    d.camera.position = {0.1, -0.2, 0.05};
    d.camera.lookAt = {1, 0, 0.2};
    d.camera.fovDeg = 90;
    d.camera.width = d.camera.height = 4;
    Material m = Material::emitter(Rgb(1.f), Rgb(0.999f));
    m.twoSided = true;
    d.materials = {m};
    d.objects = {sphere({0, 0, 0}, 1, 0)};
    const RegionResult r = renderRegion(d, GetParam(), 16, 16);
    expectClose(r, 1000.0);
    EXPECT_LT(std::fabs(r.mean - 1000.0), 0.05 * 1000.0);
    EXPECT_LT(r.lastError, r.firstError);  // converging
}

TEST_P(Stiff, SunAndNightSkyInOneScene) {
    // A plane under a 100 klx zenith sun (its disk 1.6e9 cd/m²) and a 1e-3 cd/m² night sky,
    // with an absorbing disk 10 m up whose umbra receives the sky alone: 16 000 cd/m² in the
    // sun, 5e-4 cd/m² in the umbra, both from one scene.
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f)), Material::absorber()};
    d.objects = {floorPlane(0)};
    ObjectDesc disk;
    disk.name = "occluder";
    disk.mesh = makeDisk({0, 0, 10}, {0, 0, -1}, 0.5, 256);
    disk.material = 1;
    disk.convex = true;
    d.objects.push_back(disk);
    d.lights = {sun({0, 0, 1}, 1e5), uniformSky(1e-3f)};
    d.camera = lookDown({0, 0, 1}, 20, 8, 8);  // the umbra (radius 0.45 m): +-0.18 m seen
    const double fDisk = 0.25 / (0.25 + 100);  // configuration factor of the disk
    expectClose(renderRegion(d, GetParam(), 8, 8), 0.5 * 1e-3 * (1 - fDisk));
    d.camera = lookDown({3, 0, 1}, 20, 8, 8);  // in the sun
    expectClose(renderRegion(d, GetParam(), 8, 4), 0.5 * (1e5 + kPiD * 1e-3) / kPiD);
}

TEST_P(Stiff, GrazingSunAt899Degrees) {
    // The sun 0.1° above the horizon: E = E_n sin(0.1°) on the plane. (A disk of 0.01°: the
    // real sun, 0.533° wide, would be partly below the horizon at this elevation.)
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f))};
    d.objects = {floorPlane(0, 1000)};
    const double el = 0.1 * kPiD / 180;
    d.lights = {sun({std::cos(el), 0, std::sin(el)}, 1e5)};
    d.lights[0].angularDiameterDeg = 0.01;
    d.camera = lookDown({0, 0, 1}, 20, 8, 8);
    expectClose(renderRegion(d, GetParam(), 8, 4), 0.5 * 1e5 * std::sin(el) / kPiD, 1e-4);
}

TEST_P(Stiff, TotalInternalReflectionTrapsLightInAGlassCube) {
    // Inside a glass cube (n 1.5), a ray along (1, 1, 1) meets every face at 54.7°, beyond the
    // critical angle 41.8°: it never leaves, so the luminance seen is exactly 0, and the path
    // must end (at the depth limit: lossless TIR gives Russian roulette nothing to cut).
    SceneDescription d;
    d.materials = {Material::dielectric(1.5f)};
    ObjectDesc cube;
    cube.name = "glass cube";
    cube.mesh = makeBox({0, 0, 0}, {1, 1, 1}, 0);
    cube.convex = true;
    d.objects = {cube};
    d.lights = {uniformSky(1000.f)};
    d.camera.position = {0.1, -0.05, 0.02};
    d.camera.lookAt = {1.1, 0.95, 1.02};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 1;
    d.camera.width = d.camera.height = 2;
    const RegionResult r = renderRegion(d, GetParam(), 2, 2, 0, -1, 0, -1, 2000);
    expectFiniteImage(r.render);
    EXPECT_EQ(r.mean, 0.0);
    // Looking along an axis instead, the sky is seen through one face.
    d.camera.lookAt = {0.1, -0.05, 1.02};
    d.camera.up = {0, 1, 0};
    const RegionResult out = renderRegion(d, GetParam(), 4, 4, 0, -1, 0, -1, 2000);
    expectFiniteImage(out.render);
    EXPECT_GT(out.mean, 100.0);
}

class StiffIor : public ::testing::TestWithParam<std::tuple<const char*, float>> {};

TEST_P(StiffIor, GlassPaneAtNormalIncidenceForExtremeIndices) {
    // L = (1 - R) L_behind + R L_front, R = 2 R1 / (1 + R1), R1 = ((n - 1) / (n + 1))²:
    // n = 1.0001 (an almost invisible pane) and n = 4 (R1 = 0.36).
    const auto [method, n] = GetParam();
    SceneDescription d;
    d.materials = {Material::dielectric(n), Material::emitter(Rgb(100.f)),
                   Material::emitter(Rgb(1000.f))};
    ObjectDesc pane;
    pane.name = "pane";
    pane.mesh = makeBox({0, 0, 0}, {2, 0.01, 2}, 0);
    pane.convex = true;
    d.objects = {pane, rectangle({-3, 1, -3}, {6, 0, 0}, {0, 0, 6}, 1, "behind"),
                 rectangle({-3, -3, -3}, {0, 0, 6}, {6, 0, 0}, 2, "front")};
    d.camera.position = {0, -2, 0};
    d.camera.lookAt = {0, 0, 0};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 4;
    d.camera.width = d.camera.height = 4;
    const double r1 = std::pow((n - 1.0) / (n + 1.0), 2), r = 2 * r1 / (1 + r1);
    expectClose(renderRegion(d, method, 8, 8), (1 - r) * 100 + r * 1000, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Methods, StiffIor,
                         ::testing::Combine(::testing::Values("pt", "pm", "cpim"),
                                            ::testing::Values(1.0001f, 4.0f)));

TEST_P(Stiff, ALightSmallerThanAPixel) {
    // A sphere of radius 0.1 mm and 1e8 cd/m², 1 m above a plane: E = L pi r² / d² = pi lx,
    // so the plane's luminance below it is 0.5 cd/m². A second camera sees the sphere itself
    // as 1/150 of a pixel: finite, and the pixel's mean carries its flux.
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f)), Material::emitter(Rgb(1e8f))};
    d.objects = {floorPlane(0), sphere({0, 0, 1}, 1e-4, 1, "tiny lamp")};
    d.camera.position = {0.5, 0, 0.2};
    d.camera.lookAt = {0, 0, 0};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 0.5;
    d.camera.width = d.camera.height = 4;
    expectClose(renderRegion(d, GetParam(), 8, 4), 0.5, 1e-4);
    d.camera.position = {0, -1, 1};
    d.camera.lookAt = {0, 0, 1};
    d.camera.fovDeg = 2;
    d.camera.width = d.camera.height = 15;
    expectFiniteImage(renderRegion(d, GetParam(), 2, 4).render);
}

TEST_P(Stiff, ATriangleOf1e12SquareMetres) {
    // An emitting triangle of 1e-12 m² at 1e12 cd/m² is a 1 cd source: 1 m above the plane,
    // E = 1 lx below it and L = 0.5 / pi. The sampling pdf is 1e12 per m².
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f)), Material::emitter(Rgb(1e12f))};
    ObjectDesc tri;
    tri.name = "tiny triangle";
    const double s = std::sqrt(2e-12);
    tri.mesh.positions = {{0, 0, 1}, {0, s, 1}, {s, 0, 1}};  // facing down
    tri.mesh.triangles = {{0, 1, 2}};
    tri.material = 1;
    tri.convex = true;
    d.objects = {floorPlane(0), tri};
    d.camera.position = {0.5, 0, 0.2};
    d.camera.lookAt = {0, 0, 0};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 0.5;
    d.camera.width = d.camera.height = 4;
    expectClose(renderRegion(d, GetParam(), 8, 4), 0.5 / kPiD, 1e-3);
}

TEST_P(Stiff, APhotonMapWhoseLightLandsOnOnePoint) {
    // A spot of 0.01° aimed at the plane: every photon lands within 0.2 mm. The image
    // around it must be finite, and its mean must agree with the path tracer's (same flux).
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f))};
    d.objects = {floorPlane(0)};
    LightDesc spot;
    spot.type = LightDesc::Type::Spot;
    spot.position = {0, 0, 1};
    spot.direction = {0, 0, -1};
    spot.intensity = Rgb(1e6f);
    spot.innerDeg = 0.005;
    spot.outerDeg = 0.01;
    d.lights = {spot};
    d.camera = lookDown({0, 0, 0.5}, 10, 8, 8);
    const RegionResult r = renderRegion(d, GetParam(), 8, 16);
    const RegionResult ref = renderRegion(d, "pt", 16, 64);
    expectFiniteImage(r.render);
    EXPECT_GT(ref.mean, 0.0);
    EXPECT_LE(std::fabs(r.mean - ref.mean), 4 * std::hypot(r.se, ref.se) + 0.02 * ref.mean)
        << GetParam() << " " << r.mean << " +- " << r.se << " vs pt " << ref.mean << " +- "
        << ref.se;
}

TEST_P(Stiff, NoLightAtAllIsBlackWithoutNaN) {
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.8f)), Material::dielectric(1.5f)};
    d.objects = {floorPlane(0), sphere({0, 0, 0.5}, 0.3, 1)};
    d.camera = lookDown({0, 0, 2}, 40, 8, 8);
    const RegionResult r = renderRegion(d, GetParam(), 2, 4);
    expectFiniteImage(r.render);
    EXPECT_EQ(r.mean, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, Stiff, ::testing::Values("pt", "pm", "cpim"));

TEST(StiffCaustics, SunThroughASmallPaneInAKilometreWideScene) {
    // A 100 klx zenith sun shines through a 1 m glass pane (n = 1.5) 2 m above a 0.6 m diffuse
    // patch (rho 0.5); an absorbing ground 2 km wide makes the scene 1.4 km across. The patch
    // gets the sun through the pane only: E = T E_sun with T = (1 - R1) / (1 + R1), R1 = 0.04.
    // Two estimators share it (integrators/window_chain.h): next-event estimation through the
    // window, (1 - R1)², and the caustic map, the paths reflected inside the pane (T R R T...,
    // 0.16 %). Sun photons spread over the whole scene would put one in ten million on the
    // pane; cpim aims the caustic photons of lights at infinity at its delta surfaces
    // (integrators/photon_common.h, CausticAim).
    const SceneDescription d = sunThroughPane(1, 1.5f, 1000);
    const double r1 = 0.04, t = (1 - r1) / (1 + r1);
    const RegionResult r = renderRegion(d, "cpim", 16, 8);
    expectClose(r, 0.5 / kPiD * t * 1e5, 1e-4);
    EXPECT_LT(r.se, 0.05 * 0.5 / kPiD * t * 1e5);  // the caustic is sampled, not missed
    uint64_t causticPhotons = 0;
    for (const PhaseRecord& p : r.render.phases) causticPhotons += p.stats.causticPhotons;
    EXPECT_GT(causticPhotons, 0u);  // the reflections inside the pane are the map's
}

class Windows : public ::testing::TestWithParam<const char*> {};

TEST_P(Windows, SunAndSkyThroughACoatedSheet) {
    // A 100 klx zenith sun and a 30 000 cd/m² sky (about as much light: next-event estimation
    // picks either about half the time, so both MIS weights matter) over a sheet (transmittance
    // 0.85, reflectance 0.08) 2 km wide, 2 m above a 0.6 m patch (rho 0.5): every light reaching
    // the patch comes through the sheet, E = T (E_sun + pi L_sky), plus the patch's own light
    // mirrored back by the sheet (first order: R rho / pi times the 0.0224 sr its image 4 m away
    // subtends). Next-event estimation sees the lights through the window, BSDF sampling the sky
    // through it too, with the complementary MIS weight; a path tracer without windows would see
    // the sun only by hitting its 0.5° disc by chance, and photons none of it.
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.5f)), Material::coated(Rgb(0.08f), Rgb(0.85f)),
                   Material::absorber()};
    d.objects = {rectangle({-0.3, -0.3, 0}, {0.6, 0, 0}, {0, 0.6, 0}, 0, "patch"),
                 rectangle({-1000, -1000, 2}, {2000, 0, 0}, {0, 2000, 0}, 1, "sheet"),
                 rectangle({-1000, -1000, -1}, {2000, 0, 0}, {0, 2000, 0}, 2, "ground")};
    d.lights = {sun({0, 0, 1}, 1e5), uniformSky(30000.f)};
    d.camera = lookDown({0, 0, 1}, 20, 8, 8);
    const double E = 0.85 * (1e5 + kPiD * 30000);
    const double image = 4 * std::asin(0.36 / (0.36 + 4 * 16));
    const RegionResult rr = renderRegion(d, GetParam(), 16, 8);
    expectClose(rr, 0.5 / kPiD * E * (1 + 0.08 * 0.5 / kPiD * image), 2e-4);
}

TEST_P(Windows, SunThroughAGlassPane) {
    // A zenith sun through a 6 m pane of index 4 (R1 = 0.36) onto the patch: E = T E_sun with
    // T = (1 - R1) / (1 + R1), the sum of next-event estimation through the window, (1 - R1)²,
    // and of the light reflected inside the pane (13 % of the whole), which photons find
    // (pm, cpim; 64 light paths per camera sample so that enough land on the patch). The path
    // tracer finds that second part only by hitting the sun's disc, by chance: it is held
    // to the window's share and must not exceed the whole (counted twice it would be 1.74x).
    const SceneDescription d = sunThroughPane(6, 4.f, 3);
    const double r1 = 0.36, whole = (1 - r1) / (1 + r1), window = (1 - r1) * (1 - r1);
    const double L = 0.5 / kPiD * 1e5;
    if (std::string(GetParam()) == "pt") {
        const RegionResult r = renderRegion(d, "pt", 16, 8);
        expectFiniteImage(r.render);
        EXPECT_GE(r.mean, L * window - 4 * r.se - 1e-4 * L * window);
        EXPECT_LE(r.mean, L * whole + 4 * r.se);
    } else {
        expectClose(renderRegion(d, GetParam(), 32, 8, 0, -1, 0, -1, 16384, 64), L * whole, 1e-4);
    }
}

TEST_P(Windows, SunThroughAPileOfPanesBeyondTheShadowRaysReach) {
    // Five panes (n = 1.5) stacked: ten faces, more than a shadow ray follows (kMaxWindowFaces
    // 8), so all of this light is the photons' (a caustic), none next-event estimation's; a
    // pile of N plates transmits (1 - R1) / (1 + (2N - 1) R1) at normal incidence, all the
    // reflections between them included (Stokes).
    SceneDescription d = sunThroughPane(6, 1.5f, 3);
    for (int k = 1; k < 5; ++k) {
        ObjectDesc more = d.objects[1];
        more.mesh = makeBox({0, 0, 2.0025 + 0.1 * k}, {6, 6, 0.005}, 0);
        d.objects.push_back(more);
    }
    const double r1 = 0.04, whole = (1 - r1) / (1 + 9 * r1);
    const double L = 0.5 / kPiD * 1e5;
    if (std::string(GetParam()) == "pt") {  // finds it only by hitting the disc: not twice
        const RegionResult r = renderRegion(d, "pt", 16, 8);
        expectFiniteImage(r.render);
        EXPECT_LE(r.mean, L * whole + 4 * r.se);
    } else {
        expectClose(renderRegion(d, GetParam(), 32, 8, 0, -1, 0, -1, 16384, 64), L * whole, 1e-4);
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, Windows, ::testing::Values("pt", "pm", "cpim"));

TEST(StiffCaustics, OpenSceneWhoseImphotonsNoLightPathFinds) {
    // A zenith sun over a 2 km ground (rho 0.8) and a 4 m wall (rho 0.8) seen from 3 m: the
    // wall is lit only by light from the ground, much of it after several bounces between
    // ground and wall. Sun paths leave a 1.4 km disc, so the imphotons on the ground in front
    // of the wall get no hit: cpim must notice, let its camera paths go on (cpim.h, "Starved
    // imphotons") and agree with the path tracer.
    const SceneDescription d = sunlitWallOverGround();
    // 64 phases: cpim without the fallback is 3.8 % low here, 7 standard errors. The guide
    // (light_guide.h) is off: it would aim some light paths at the imphotons.
    const RegionResult pt = renderRegion(d, "pt", 64, 16);
    const RegionResult cpim =
        renderRegion(d, "cpim", 64, 16, 0, -1, 0, -1, 16384, 1, LightGuide::Off);
    expectFiniteImage(cpim.render);
    EXPECT_LE(std::fabs(cpim.mean - pt.mean), 4 * std::hypot(cpim.se, pt.se))
        << "cpim " << cpim.mean << " +- " << cpim.se << ", pt " << pt.mean << " +- " << pt.se;
    int continued = 0, probes = 0;
    for (const PhaseRecord& p : cpim.render.phases) {
        continued += p.stats.cameraContinues ? 1 : 0;
        probes += p.stats.cameraContinues && p.stats.imphotons > 0 ? 1 : 0;
    }
    EXPECT_EQ(continued, 63);  // all but the first; the probes (one in 16) go on too
    EXPECT_EQ(probes, 3);      // phases 17, 33, 49: imphotons stored, their hits counted
    // With the guide some light paths reach the imphotons, which then serve in the phases
    // whose hits suffice: the same luminance.
    const RegionResult guided =
        renderRegion(d, "cpim", 64, 16, 0, -1, 0, -1, 16384, 1, LightGuide::On);
    EXPECT_LE(std::fabs(guided.mean - pt.mean), 4 * std::hypot(guided.se, pt.se))
        << "guided cpim " << guided.mean << " +- " << guided.se << ", pt " << pt.mean;
    EXPECT_TRUE(guided.render.phases[0].stats.guide);
}

TEST(StiffCaustics, TheLightPathsThatReachAnImphotonAreCounted) {
    // What guiding light paths changes: in a closed room a share of cpim's light paths hit an
    // imphoton; over the open ground (a 1.4 km disc of sun paths for a few square metres in
    // view) none does, unless the guide aims some of them at the imphotons.
    RenderSettings s;
    s.method = "cpim";
    s.phases = 1;
    s.samplesPerPhase = 4;
    s.photon.guideLightPaths = LightGuide::On;
    const PhaseStats closed = render(*Scene::build(lampRoom(32, 24)), s).phases[0].stats;
    const PhaseStats guided = render(*Scene::build(sunlitWallOverGround()), s).phases[0].stats;
    s.photon.guideLightPaths = LightGuide::Auto;  // leaves it off
    const PhaseStats open = render(*Scene::build(sunlitWallOverGround()), s).phases[0].stats;
    for (const PhaseStats* p : {&closed, &open, &guided}) {
        ASSERT_TRUE(p->imphotonsStored);
        EXPECT_LE(p->lightPathsReachingImphotons, p->imphotonHits);  // each had a hit
        EXPECT_LE(p->lightPathsReachingImphotons, p->lightPaths + p->guidedLightPaths);
    }
    // The room (no light at infinity): 3.8 %, no guide (the Cornell box at 160 x 120: 41 %).
    EXPECT_FALSE(closed.guide);
    EXPECT_GT(100 * closed.lightPathsReachingImphotons, closed.lightPaths)
        << closed.lightPathsReachingImphotons << " of " << closed.lightPaths;
    // The open ground: none, and with the guide 1 %, all of them the guide's.
    EXPECT_FALSE(open.guide);
    EXPECT_EQ(open.lightPathsReachingImphotons, 0u);
    EXPECT_TRUE(guided.guide);
    EXPECT_GT(200 * guided.guidedPathsReachingImphotons, guided.guidedLightPaths)
        << guided.guidedPathsReachingImphotons << " of " << guided.guidedLightPaths;
    EXPECT_EQ(guided.guidedPathsReachingImphotons, guided.lightPathsReachingImphotons);
}

TEST(StiffGeometry, AMirrorThroughAZeroOfRenderCoordinatesDoesNotHitItself) {
    // The camera at the world origin puts the plane z = 0 at render z = 0: its points' z is
    // exact, so their error bound along the normal is 0. A ray reflected there must still
    // leave the plane (Embree accepts a hit at t = 0).
    SceneDescription d;
    d.camera = lookDown({0, 0, 0}, 40, 8, 8);
    d.materials = {Material::mirror(Rgb(0.9f))};
    d.objects = {rectangle({-3, -3, 0}, {6, 0, 0}, {0, 6, 0}, 0, "mirror")};
    const auto scene = Scene::build(d);
    SurfaceHit hit;
    const Vec3 down = normalize(Vec3(-0.5f, 0.1f, -0.87f));
    ASSERT_TRUE(scene->intersect(Ray{{0.7f, 0.3f, 2}, down}, &hit));
    EXPECT_EQ(hit.p.z, 0.f);
    const Vec3 up(down.x, down.y, -down.z);
    SurfaceHit again;
    EXPECT_FALSE(scene->intersect(scene->spawnRay(hit, up), &again));
}
