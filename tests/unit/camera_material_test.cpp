// Cameras (perspective and fisheye projections) and textured emitters.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "imphoton/materials/material.h"
#include "imphoton/scene/camera.h"

using namespace imphoton;

TEST(Camera, EquidistantFisheyeMapsRadiusLinearlyToAngle) {
    const Camera cam(CameraType::Fisheye, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 180.f, 101, 101);
    const Ray centre = *cam.generateRay(50.5f, 50.5f);
    EXPECT_NEAR(centre.d.y, 1.f, 1e-6f);
    // Half way to the rim: 45° off axis (equidistant: r proportional to theta).
    const Ray half = *cam.generateRay(50.5f + 25.25f, 50.5f);
    EXPECT_NEAR(std::acos(half.d.y), degToRad(45.f), 1e-4f);
    EXPECT_GT(half.d.x, 0.f);  // image right is world right
    const Ray up = *cam.generateRay(50.5f, 50.5f - 25.25f);
    EXPECT_NEAR(std::acos(up.d.z), degToRad(45.f), 1e-4f);
    // At the rim the ray is perpendicular to the view direction; outside there is none.
    EXPECT_NEAR(cam.generateRay(101.f, 50.5f)->d.y, 0.f, 1e-6f);
    EXPECT_FALSE(cam.generateRay(100.9f, 100.9f).has_value());
    EXPECT_FALSE(cam.pixelHasView(0, 0));
    EXPECT_TRUE(cam.pixelHasView(50, 50));
}

TEST(Camera, EquisolidFisheyeAndPerspectiveFieldOfView) {
    const Camera eq(CameraType::Fisheye, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 180.f, 100, 100,
                    FisheyeProjection::Equisolid);
    // Equisolid: r = 2 f sin(theta / 2); at r = R/2, sin(theta/2) = sin(45°)/2.
    const Ray r = *eq.generateRay(75.f, 50.f);
    EXPECT_NEAR(std::acos(r.d.y), 2 * std::asin(std::sin(degToRad(45.f)) / 2), 1e-4f);
    const Camera p(CameraType::Perspective, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 40.f, 200, 100);
    // Vertical field of view: the top edge is 20° above the axis.
    const Ray top = *p.generateRay(100.f, 0.f);
    EXPECT_NEAR(std::atan2(top.d.z, top.d.y), degToRad(20.f), 1e-5f);
}

TEST(Emitter, TextureWithBlackLevelAndSidedness) {
    auto tex = std::make_shared<ImageRgb>();
    tex->width = 2;
    tex->height = 1;
    tex->pixels = {Rgb(0.f), Rgb(1.f)};  // a black and a white LCD pixel
    Material m = Material::emitter(Rgb(1000.f));
    m.texture = tex;
    m.blackLevel = 0.001f;  // contrast 1000:1
    EXPECT_FLOAT_EQ(m.emission({0.25f, 0.5f}, 1.f).luminance(), 1.f);
    EXPECT_FLOAT_EQ(m.emission({0.75f, 0.5f}, 1.f).luminance(), 1000.f);
    EXPECT_TRUE(m.emission({0.75f, 0.5f}, -0.5f).isBlack());  // one-sided
    m.twoSided = true;
    EXPECT_FLOAT_EQ(m.emission({0.75f, 0.5f}, -0.5f).luminance(), 1000.f);
    EXPECT_NEAR(m.meanEmission().luminance(), 0.5f * (1.f + 1000.f), 1e-2f);
}
