// Russian roulette of camera paths (CameraPathState::survivesRoulette): it counts the non-delta
// vertices only, so a camera behind glass or a mirror — the driver behind a windshield — pays
// no extra noise for the delta events in front of it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "imphoton/integrators/camera_path.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"
#include "support/render_region.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

TEST(CameraRoulette, NeverPlaysBeforeTheThirdNonDeltaVertex) {
    CameraPathState st;
    st.beta = Rgb(1e-3f);
    Pcg32 rng(7, 1), untouched(7, 1);
    for (st.scatterings = 0; st.scatterings < 3; ++st.scatterings) {
        EXPECT_TRUE(st.survivesRoulette(rng));
        EXPECT_FLOAT_EQ(st.beta.g, 1e-3f);
    }
    EXPECT_EQ(rng.uniform(), untouched.uniform()) << "no random number drawn";
}

TEST(CameraRoulette, SurvivesWithItsThroughputAndDividesByIt) {
    // From the third non-delta vertex: survival probability max(beta) x etaScale, and the
    // survivors' throughput divided by it (unbiased: E[beta] stays 0.25).
    Pcg32 rng(11, 3);
    const int n = 40000;
    int survived = 0;
    for (int i = 0; i < n; ++i) {
        CameraPathState st;
        st.scatterings = 3;
        st.beta = Rgb(0.25f, 0.1f, 0.05f);
        if (!st.survivesRoulette(rng)) continue;
        ++survived;
        EXPECT_FLOAT_EQ(st.beta.r, 1.f);
        EXPECT_FLOAT_EQ(st.beta.b, 0.2f);
    }
    const double p = 0.25, sigma = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(survived) / n, p, 4 * sigma);
}

namespace {

// A dark ground (rho 0.1, 2 km) under a sky of 1000 cd/m² toward +Y and 3000 cd/m² toward -Y
// (an environment map: sampled by luminance, not by the cosine, so its direct light has noise),
// seen straight down from 5 m, through a 5 mm pane (index 1.01, so that choosing its
// reflection adds almost no noise of its own) 1 m above the ground or without it.
SceneDescription groundUnderSky(bool pane) {
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.1f)), Material::dielectric(1.01f)};
    d.objects = {rectangle({-1000, -1000, 0}, {2000, 0, 0}, {0, 2000, 0}, 0, "ground")};
    if (pane) {
        ObjectDesc o;
        o.name = "pane";
        o.mesh = makeBox({0, 0, 1}, {4, 4, 0.005}, 0);
        o.material = 1;
        o.convex = true;
        d.objects.push_back(o);
    }
    auto sky = std::make_shared<ImageRgb>();
    sky->width = 8;
    sky->height = 4;
    for (int y = 0; y < sky->height; ++y)
        for (int x = 0; x < sky->width; ++x) sky->pixels.push_back(Rgb(x < 4 ? 1000.f : 3000.f));
    LightDesc env;
    env.type = LightDesc::Type::EnvMap;
    env.envmap = sky;
    d.lights = {env};
    d.camera = lookDown({0, 0, 5}, 20, 16, 16);
    return d;
}

}  // namespace

class RouletteBehindGlass : public ::testing::TestWithParam<const char*> {};

TEST_P(RouletteBehindGlass, AGroundSeenThroughAPaneIsNoNoisierThanSeenDirectly) {
    // Under a sky whose radiance depends on the azimuth only, an unoccluded Lambertian ground
    // has L_g = rho x the sky's mean radiance over the azimuth (2000 cd/m²); the
    // pane's faces pass (1 - F)^2 of it on the way to the ground and again to the camera. The
    // pane's two delta events put the ground at the path's third vertex: a roulette counting
    // them would cut 90 % of the ground's BSDF-sampled rays to the sky — half its light by MIS
    // — and multiply the per-pixel error (measured: 4.8x for pt; 1.5x for cpim, whose
    // first-vertex filter averages part of it).
    const RegionResult open = renderRegion(groundUnderSky(false), GetParam(), 16, 4);
    const RegionResult glazed = renderRegion(groundUnderSky(true), GetParam(), 16, 4);
    const double F = std::pow((1.01 - 1) / (1.01 + 1), 2);
    const double exact = 0.1 * 2000;
    EXPECT_LE(std::fabs(open.mean - exact), 4 * open.se) << open.mean << " +- " << open.se;
    const double T4 = std::pow(1 - F, 4);
    EXPECT_LE(std::fabs(glazed.mean - T4 * exact), 4 * glazed.se + 1e-3 * exact)
        << glazed.mean << " +- " << glazed.se;
    // The film's mean relative standard error over 256 pixels (measured through the pane
    // against without: 1.00 for pt, 0.71 for cpim).
    const double ratio = glazed.lastError / open.lastError;
    EXPECT_LT(ratio, 1.25) << "ratio " << ratio << ", through the pane " << glazed.lastError
                           << ", open " << open.lastError;
}

INSTANTIATE_TEST_SUITE_P(Methods, RouletteBehindGlass, ::testing::Values("pt", "cpim"));
