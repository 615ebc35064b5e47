// cpim's depth rule (integrators/cpim/cpim_camera.h): where a camera path stores its imphoton.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/integrators/cpim/cpim_camera.h"
#include "imphoton/lights/area.h"

using namespace imphoton;

TEST(ImphotonDepth, StoresAtTheMergeDepthAwayFromLightsAndSpikes) {
    const Material diffuse = Material::diffuse(Rgb(0.5f));
    const std::vector<LightBound> none;
    EXPECT_FALSE(storeImphotonHere(diffuse, 1, 2, {0, 0, 0}, 0.01f, none));
    EXPECT_TRUE(storeImphotonHere(diffuse, 2, 2, {0, 0, 0}, 0.01f, none));
    EXPECT_FALSE(storeImphotonHere(diffuse, 2, 3, {0, 0, 0}, 0.01f, none));
}

TEST(ImphotonDepth, NearSpecularGlossyVerticesPassItOnAtMostTwice) {
    const Material spike = Material::glossy(Rgb(0.9f), 0.05f);
    const Material broad = Material::glossy(Rgb(0.9f), 0.3f);
    const std::vector<LightBound> none;
    EXPECT_FALSE(storeImphotonHere(spike, 2, 2, {0, 0, 0}, 0.01f, none));
    EXPECT_FALSE(storeImphotonHere(spike, 3, 2, {0, 0, 0}, 0.01f, none));
    EXPECT_TRUE(storeImphotonHere(spike, 4, 2, {0, 0, 0}, 0.01f, none));
    EXPECT_TRUE(storeImphotonHere(broad, 2, 2, {0, 0, 0}, 0.01f, none));
}

TEST(ImphotonDepth, VerticesWithinTenRadiiOfALightPassItOn) {
    // A point light at the origin and a lamp of radius 0.5 m at x = 10 m.
    const Material diffuse = Material::diffuse(Rgb(0.5f));
    const std::vector<LightBound> lights = {{{0, 0, 0}, 0.f}, {{10, 0, 0}, 0.5f}};
    const float r = 0.01f;
    EXPECT_FALSE(storeImphotonHere(diffuse, 2, 2, {0, 0.09f, 0}, r, lights));  // 9 r
    EXPECT_TRUE(storeImphotonHere(diffuse, 2, 2, {0, 0.11f, 0}, r, lights));   // 11 r
    EXPECT_FALSE(
        storeImphotonHere(diffuse, 2, 2, {10, 0.59f, 0}, r, lights));  // 9 r off its surface
    EXPECT_TRUE(storeImphotonHere(diffuse, 2, 2, {10, 0.61f, 0}, r, lights));
    EXPECT_TRUE(storeImphotonHere(diffuse, 4, 2, {0, 0.01f, 0}, r, lights));  // at most twice
}

TEST(ImphotonDepth, AnAreaLightIsBoundedByASphereAboutItsCentroid) {
    // A unit square at z = 1: centroid (0.5, 0.5, 1), corners sqrt(0.5) away.
    TriangleMesh m;
    m.positions = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    const Material lamp = Material::emitter(Rgb(10.f));
    const AreaLight a(&m, &lamp);
    EXPECT_NEAR(a.centroid().x, 0.5f, 1e-6f);
    EXPECT_NEAR(a.centroid().y, 0.5f, 1e-6f);
    EXPECT_NEAR(a.centroid().z, 1.f, 1e-6f);
    EXPECT_NEAR(a.boundingRadius(), std::sqrt(0.5f), 1e-6f);
    Sphere s{{1, 2, 3}, 0.25f};
    EXPECT_EQ(AreaLight(&s, &lamp).boundingRadius(), 0.25f);
}
