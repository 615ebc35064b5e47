// Shadow rays through windows (integrators/window_chain.h): the transmittance a light at
// infinity is seen with through panes and coatings, against Fresnel's closed form, and the
// cases that must see nothing (opaque, bent, too many faces).
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/integrators/photon_common.h"
#include "imphoton/integrators/window_chain.h"
#include "imphoton/materials/fresnel.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

ObjectDesc pane(double z, uint32_t material, double side = 1.0, double thickness = 0.005) {
    ObjectDesc o;
    o.name = "pane";
    o.mesh = makeBox({0, 0, z}, {side, side, thickness}, 0);
    o.material = material;
    o.convex = true;
    return o;
}

SceneDescription withCamera(std::vector<Material> materials, std::vector<ObjectDesc> objects) {
    SceneDescription d;
    d.materials = std::move(materials);
    d.objects = std::move(objects);
    d.camera = lookDown({0, 0, 5}, 20, 4, 4);
    return d;
}

// The shadow ray from the origin along w, through whatever the scene holds.
Rgb transmittanceFromOrigin(const SceneDescription& d, Vec3 w, Vec3* exit = nullptr) {
    const auto scene = Scene::build(d);
    // Render coordinates put the camera at the origin: the world origin is at -camera.
    const Vec3 o = Vec3(0, 0, 0) - Vec3(0, 0, 5);
    uint64_t rays = 0;
    return windowTransmittance(*scene, Ray{o, normalize(w)}, &rays, exit);
}

}  // namespace

TEST(WindowChain, PaneAtObliqueIncidenceTransmitsBothFresnelFactors) {
    // A 5 mm pane (n = 1.5) at 1 m, seen 40° off its normal: the faces transmit 1 - F(40°) each
    // (F is the same from inside at the refracted angle), and the ray leaves as it came.
    const auto d = withCamera({Material::dielectric(1.5f)}, {pane(1.0, 0, 4.0)});
    const float c = std::cos(40.f * kPi / 180.f);
    const Vec3 w(std::sqrt(1 - c * c), 0, c);
    Vec3 exit;
    const Rgb T = transmittanceFromOrigin(d, w, &exit);
    const float t1 = 1.f - fresnelDielectric(c, 1.5f);
    EXPECT_NEAR(T.g, t1 * t1, 1e-5f);
    EXPECT_LT(length(exit - w), 1e-6f);
}

TEST(WindowChain, TwoPanesAndACoatingMultiply) {
    const auto d = withCamera(
        {Material::dielectric(1.5f), Material::coated(Rgb(0.1f), Rgb(0.7f, 0.8f, 0.9f))},
        {pane(1.0, 0), pane(1.2, 0), rectangle({-1, -1, 1.5}, {2, 0, 0}, {0, 2, 0}, 1, "coating")});
    const Rgb T = transmittanceFromOrigin(d, {0, 0, 1});
    const float t1 = 1.f - fresnelDielectric(1.f, 1.5f);  // 0.96 per face
    const float glass = t1 * t1 * t1 * t1;
    EXPECT_NEAR(T.r, glass * 0.7f, 1e-5f);
    EXPECT_NEAR(T.b, glass * 0.9f, 1e-5f);
}

TEST(WindowChain, OpaqueSurfaceBehindTheWindowBlocks) {
    const auto d =
        withCamera({Material::dielectric(1.5f), Material::diffuse(Rgb(0.5f))},
                   {pane(1.0, 0), rectangle({-0.1, -0.1, 2}, {0.2, 0, 0}, {0, 0.2, 0}, 1)});
    EXPECT_TRUE(transmittanceFromOrigin(d, {0, 0, 1}).isBlack());
    // ... but not a ray that passes beside it.
    EXPECT_FALSE(transmittanceFromOrigin(d, {0.2f, 0, 1}).isBlack());
}

TEST(WindowChain, AWedgeBendsTheRayAndPassesNothing) {
    // Two glass faces 1 mrad apart: the ray leaves 0.5 mrad off, outside kWindowAngle, so
    // this light is a caustic's (photons), not next-event estimation's.
    const double tilt = 1e-3;
    const auto d = withCamera(
        {Material::dielectric(1.5f)},
        {rectangle({-1, -1, 1}, {0, 2, 0}, {2, 0, 0}, 0, "below"),  // normal -z: outside below
         rectangle({-1, -1, 1.01 - tilt}, {2, 0, 2 * tilt}, {0, 2, 0}, 0, "above")});
    Vec3 exit;
    EXPECT_TRUE(transmittanceFromOrigin(d, {0, 0, 1}, &exit).isBlack());
    EXPECT_GT(length(exit - Vec3(0, 0, 1)), 4e-4f);
    EXPECT_LT(length(exit - Vec3(0, 0, 1)), 6e-4f);
}

TEST(WindowChain, MoreFacesThanTheLimitPassNothing) {
    std::vector<ObjectDesc> panes;
    for (int i = 0; i <= kMaxWindowFaces / 2; ++i) panes.push_back(pane(1.0 + 0.1 * i, 0));
    EXPECT_TRUE(transmittanceFromOrigin(withCamera({Material::dielectric(1.5f)}, panes), {0, 0, 1})
                    .isBlack());
    panes.pop_back();
    EXPECT_FALSE(transmittanceFromOrigin(withCamera({Material::dielectric(1.5f)}, panes), {0, 0, 1})
                     .isBlack());
}

TEST(AimedLightPaths, StartOutsideTheWholeScene) {
    // Paths from a light at infinity aimed at a small sphere (cpim's caustic photons aimed at
    // the delta surfaces) start outside the scene's bounding sphere, so that anything
    // between the light and the aimed sphere still shades them; they still cross the sphere.
    SceneDescription d;
    d.camera = lookDown({0, 0, 5}, 20, 4, 4);
    d.materials = {Material::diffuse(Rgb(0.5f))};
    d.objects = {rectangle({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}, 0, "ground")};
    LightDesc sunDesc;
    sunDesc.type = LightDesc::Type::Sun;
    sunDesc.direction = {0.3, 0.2, 1};
    sunDesc.illuminance = Rgb(1e5f);
    d.lights = {sunDesc};
    const auto scene = Scene::build(d);
    const Vec3 aimCentre(1, 2, -4);  // render coordinates: the camera is at the origin
    Pcg32 rng(7, 9);
    for (int i = 0; i < 100; ++i) {
        const auto p = emitLightPath(*scene, rng, aimCentre, 0.5f);
        ASSERT_TRUE(p);
        EXPECT_GE(length(p->ray.o - scene->center()), scene->radius());
        // The line still passes within the aimed sphere.
        const Vec3 w = aimCentre - p->ray.o;
        const Vec3 closest = p->ray.o + p->ray.d * dot(w, p->ray.d);
        EXPECT_LE(length(closest - aimCentre), 0.5f * 1.001f);
    }
}
