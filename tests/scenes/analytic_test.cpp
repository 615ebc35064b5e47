// Whole renders against closed forms. Each comparison is made on the mean of a pixel region,
// with the tolerance taken from the renderer's own standard error: |computed - exact| must be
// within 3 standard errors (plus the reference's quadrature error) and within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/render/renderer.h"
#include "support/scenes.h"
#include "support/stats.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

void expectAgreement(const RegionEstimate& r, double exact, const std::string& what,
                     double quadErr = 0) {
    ASSERT_GT(r.pixels, 0u) << what;
    const double diff = std::fabs(r.mean - exact);
    EXPECT_LE(diff, 3 * r.stdErr + quadErr + 1e-6 * exact)
        << what << ": computed " << r.mean << " +- " << r.stdErr << ", exact " << exact;
    EXPECT_LE(diff, 0.01 * exact) << what << ": computed " << r.mean << ", exact " << exact;
}

// A closed sphere of radius 1 that emits 1 cd/m² on both sides and reflects rho, seen from
// near its centre by a pixels x pixels camera.
SceneDescription furnace(double rho, int pixels) {
    SceneDescription d;
    d.camera.position = {0, 0, 0};
    d.camera.lookAt = {1, 0, 0.2};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 90;
    d.camera.width = d.camera.height = pixels;
    Material m = Material::emitter(Rgb(1.f), Rgb(static_cast<float>(rho)));
    m.twoSided = true;
    d.materials = {m};
    d.objects = {sphere({0.1, -0.2, 0.05}, 1.0, 0)};
    return d;
}

RenderResult renderPhases(const Scene& scene, int phases, int spp) {
    RenderSettings s;
    s.method = "pt";
    s.phases = phases;
    s.samplesPerPhase = spp;
    s.seed = 7;
    return render(scene, s);
}

}  // namespace

TEST(AnalyticScene, PointSourceOverDiffusePlane) {
    // L(x) = rho I cos(theta) / (pi r²) with cos(theta) = h / r, across the whole plane.
    const double rho = 0.5, I = 100, h = 1.0;
    SceneDescription d;
    d.camera = lookDown({0.3, 0.2, 3}, 60, 32, 32);
    d.materials = {Material::diffuse(Rgb(static_cast<float>(rho)))};
    d.objects = {rectangle({-3, -3, 0}, {6, 0, 0}, {0, 6, 0}, 0)};
    LightDesc pl;
    pl.position = {0, 0, h};
    pl.intensity = Rgb(static_cast<float>(I));
    d.lights = {pl};
    auto scene = Scene::build(d);
    const RenderResult r = renderPhases(*scene, 8, 4);
    EXPECT_EQ(r.droppedSamples, 0u);

    // Exact pixel means by an 8x8 quadrature of the closed form over each pixel.
    const Camera& cam = scene->camera();
    const Vec3d origin = scene->origin();
    std::vector<double> exact(32 * 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            double s = 0;
            for (int a = 0; a < 8; ++a)
                for (int b = 0; b < 8; ++b) {
                    const Ray ray = *cam.generateRay(x + (a + 0.5f) / 8, y + (b + 0.5f) / 8);
                    const double t = -(origin.z + ray.o.z) / ray.d.z;
                    const double px = origin.x + ray.o.x + t * ray.d.x,
                                 py = origin.y + ray.o.y + t * ray.d.y;
                    const double r2 = px * px + py * py + h * h;
                    s += rho * I * (h / std::sqrt(r2)) / (std::numbers::pi * r2);
                }
            exact[y * 32 + x] = s / 64;
        }
    // Compare in four bands of distance from the image corner nearest the foot of the light.
    for (int band = 0; band < 4; ++band) {
        auto in = [&](int x, int y) { return (x + y) / 16 == band; };
        const RegionEstimate est = regionMean(r.film, in);
        double ex = 0;
        size_t n = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x)
                if (in(x, y)) ex += exact[y * 32 + x], ++n;
        ex /= n;
        // The pixel quadrature is accurate to well below 1e-4 relative for this smooth field.
        expectAgreement(est, ex, "band " + std::to_string(band), 1e-4 * ex);
    }
}

TEST(AnalyticScene, DiffusePlaneUnderUniformSky) {
    // L = rho L_sky: light sampling and BSDF sampling share the cosine pdf here, so the MIS
    // weights must sum to exactly one for the estimate to be exact.
    SceneDescription d;
    d.camera = lookDown({0, 0, 2}, 50, 24, 24);
    d.materials = {Material::diffuse(Rgb(0.6f))};
    d.objects = {rectangle({-5, -5, 0}, {10, 0, 0}, {0, 10, 0}, 0)};
    d.lights = {uniformSky(1000.f)};
    auto scene = Scene::build(d);
    const RenderResult r = renderPhases(*scene, 6, 4);
    expectAgreement(regionMean(r.film, [](int, int) { return true; }), 600.0, "plane");
}

class Furnace : public ::testing::TestWithParam<double> {};

TEST_P(Furnace, ClosedEmittingEnclosure) {
    // A closed diffuse enclosure of reflectance rho emitting Le everywhere: L = Le / (1 - rho),
    // the sum over all bounces. Tests Russian roulette near rho = 1 and emitter MIS.
    const double rho = GetParam();
    auto scene = Scene::build(furnace(rho, 4));
    // Samples so that the standard error of the image mean is well under 1/3 %.
    const int spp = rho > 0.95 ? 1024 : 256;
    const RenderResult r = renderPhases(*scene, 16, spp);
    EXPECT_EQ(r.droppedSamples, 0u);
    EXPECT_EQ(r.truncatedPaths, 0u);
    expectAgreement(regionMean(r.film, [](int, int) { return true; }), 1.0 / (1.0 - rho),
                    "furnace rho=" + std::to_string(rho));
}

INSTANTIATE_TEST_SUITE_P(Reflectances, Furnace, ::testing::Values(0.5, 0.9, 0.99));

class PhotonFurnace : public ::testing::TestWithParam<const char*> {};

TEST_P(PhotonFurnace, ClosedEmittingEnclosureRho08) {
    // Uniform radiance: the density estimates have no kernel bias here, so the photon
    // methods must meet the closed form Le / (1 - rho) = 5 like the path tracer.
    auto scene = Scene::build(furnace(0.8, 8));
    RenderSettings s;
    s.method = GetParam();
    // The image mean's error comes from the scatter of its per-phase values: in the photon
    // methods all pixels of a phase share its light paths, so their errors are correlated and
    // the per-pixel errors would understate it. 32 phases make that scatter itself reliable.
    s.phases = 32;
    s.samplesPerPhase = 64;
    s.seed = 11;
    // Light paths fixed at the camera samples, so that 32 phases take a known time.
    s.photon.lightPathsPerPhase =
        static_cast<uint64_t>(scene->camera().width()) * scene->camera().height() * 64;
    RegionTracker all([](int, int) { return true; });
    const RenderResult r = render(*scene, s, nullptr, all.callback());
    EXPECT_EQ(r.method, GetParam());
    EXPECT_EQ(r.droppedSamples, 0u);
    expectAgreement(all.estimate(), 5.0, std::string("furnace ") + GetParam());
}

INSTANTIATE_TEST_SUITE_P(Methods, PhotonFurnace, ::testing::Values("pm", "cpim"));

TEST(AnalyticScene, TenKilometreGroundAndMillimetrePlate) {
    // A 10 km x 10 km ground (rho 0.3) and a 1 mm plate (rho 0.8) 1 m above it, under a
    // uniform sky, seen from 3 mm above the plate. Both must show rho L_sky: any
    // self-intersection at either scale darkens them.
    SceneDescription d;
    d.camera = lookDown({0.0001, 0.0002, 1.003}, 40, 24, 24);
    d.materials = {Material::diffuse(Rgb(0.3f)), Material::diffuse(Rgb(0.8f))};
    d.objects = {rectangle({-5000, -5000, 0}, {10000, 0, 0}, {0, 10000, 0}, 0, "ground"),
                 rectangle({-0.0005, -0.0005, 1.0}, {0.001, 0, 0}, {0, 0.001, 0}, 1, "plate")};
    d.lights = {uniformSky(1000.f)};
    auto scene = Scene::build(d);
    const RenderResult r = renderPhases(*scene, 6, 4);
    // Classify pixels by their four corner rays: all on the plate, or all beside it.
    const Camera& cam = scene->camera();
    const Vec3d o = scene->origin();
    auto onPlate = [&](float x, float y) {
        const Ray ray = *cam.generateRay(x, y);
        const double t = -(o.z + ray.o.z - 1.0) / ray.d.z;
        const double px = o.x + ray.o.x + t * ray.d.x, py = o.y + ray.o.y + t * ray.d.y;
        return std::fabs(px) < 0.0005 && std::fabs(py) < 0.0005;
    };
    auto corners = [&](int x, int y) {
        return int(onPlate(x, y)) + int(onPlate(x + 1, y)) + int(onPlate(x, y + 1)) +
               int(onPlate(x + 1, y + 1));
    };
    const RegionEstimate plate =
        regionMean(r.film, [&](int x, int y) { return corners(x, y) == 4; });
    const RegionEstimate ground =
        regionMean(r.film, [&](int x, int y) { return corners(x, y) == 0; });
    EXPECT_GT(plate.pixels, 50u);
    EXPECT_GT(ground.pixels, 50u);
    expectAgreement(plate, 800.0, "plate");
    expectAgreement(ground, 300.0, "ground");
}

TEST(AnalyticScene, GlassBeadInAUniformEnvironmentIsInvisible) {
    // A lossless dielectric in a uniform radiance field changes nothing: every path through
    // the 1 mm bead ends on L (sky above, an emitting 10 km ground below). Checks refraction,
    // total internal reflection, the radiance scaling by eta², and the offsets at the mm scale.
    // The bead floats 0.6 mm above the ground, so that the gap between the ground's edge
    // 5 km away and the sky's horizon is 1e-7 rad: no ray can slip through it.
    SceneDescription d;
    d.camera.position = {0.003, 0.0005, 0.0012};
    d.camera.lookAt = {0, 0, 0.0011};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 25;
    d.camera.width = d.camera.height = 16;
    d.materials = {Material::dielectric(1.52f), Material::emitter(Rgb(250.f))};
    d.objects = {sphere({0, 0, 0.0011}, 0.0005, 0, "bead"),
                 rectangle({-5000, -5000, 0}, {10000, 0, 0}, {0, 10000, 0}, 1, "ground")};
    d.lights = {uniformSky(250.f)};
    auto scene = Scene::build(d);
    const RenderResult r = renderPhases(*scene, 4, 8);
    EXPECT_EQ(r.droppedSamples, 0u);
    expectAgreement(regionMean(r.film, [](int, int) { return true; }), 250.0, "bead");
    for (size_t i = 0; i < 256; ++i) EXPECT_NEAR(r.film.meanY(i), 250.0, 2.5) << "pixel " << i;
}
