// The sun seen from an eye (sun/sun_view.h) against closed forms — the open beam's eye
// illuminance E_n cos(theta), a pane's Fresnel transmittance, an edge that hides half the
// disc — and the fisheye that renders without the disc (SceneDescription::cameraSeesSunDisc)
// plus the disc added exactly against the fisheye that renders it: the same eye illuminance,
// to the render's own error estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imphoton/analysis/glare.h"
#include "imphoton/materials/fresnel.h"
#include "imphoton/render/renderer.h"
#include "imphoton/sun/sun_view.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Toward the sun, `deg` from +z (the view) in the x-z plane.
Vec3d sunAt(double deg) {
    return {std::sin(deg * kDeg), 0, std::cos(deg * kDeg)};
}

LightDesc sunLight(Vec3d dir, double normalLx, double diameterDeg = 0.533) {
    LightDesc l;
    l.type = LightDesc::Type::Sun;
    l.direction = dir;
    l.illuminance = Rgb(static_cast<float>(normalLx));
    l.angularDiameterDeg = diameterDeg;
    return l;
}

// The eye at the origin looking up +z, a fisheye of 180°.
CameraDesc eyeLookingUp(int size) {
    CameraDesc c;
    c.type = CameraType::Fisheye;
    c.fovDeg = 180;
    c.position = {0, 0, 0};
    c.lookAt = {0, 0, 1};
    c.up = {0, 1, 0};
    c.width = c.height = size;
    return c;
}

ObjectDesc pane(double z, uint32_t material) {
    ObjectDesc o;
    o.name = "pane";
    o.mesh = makeBox({0, 0, z}, {60, 60, 0.005}, 0);
    o.material = material;
    o.convex = true;
    return o;
}

sun::SunView view(const SceneDescription& d) {
    const auto scene = Scene::build(d);
    const SunLight* s = sun::findSun(*scene);
    EXPECT_NE(s, nullptr);
    const Camera& cam = scene->camera();
    return sun::viewSun(*scene, *s, cam.position(), cam.frame().n);
}

// The eye under an open sky holding only a sun.
sun::SunView openSky(Vec3d dir, double normalLx) {
    SceneDescription d;
    d.camera = eyeLookingUp(16);
    d.lights = {sunLight(dir, normalLx)};
    return view(d);
}

// Ev of a fisheye render (glare analysis of its mean luminance) and its standard error.
double fisheyeEv(const Scene& scene, const RenderSettings& rs, const analysis::GlareOptions& go,
                 double* se) {
    const RenderResult r = render(scene, rs);
    analysis::LuminanceImage img, err;
    img.width = err.width = r.film.width();
    img.height = err.height = r.film.height();
    for (int i = 0; i < img.width * img.height; ++i) {
        img.Y.push_back(static_cast<float>(std::max(0.0, r.film.meanY(i))));
        err.Y.push_back(static_cast<float>(r.film.stdErrY(i)));
    }
    *se = analysis::eyeIlluminanceStdErr(err, go);
    return analysis::analyseGlare(img, go).evLx;
}

}  // namespace

TEST(SunView, OpenBeamGivesNormalIlluminanceTimesCosine) {
    const sun::SunView v = openSky(sunAt(30), 80000);
    EXPECT_DOUBLE_EQ(v.visibleFraction, 1.0);
    EXPECT_NEAR(v.transmittance, 1.0, 1e-6);
    EXPECT_NEAR(v.normalIlluminanceLx, 80000, 80000 * 1e-5);
    EXPECT_NEAR(v.angleFromViewDeg, 30, 1e-3);
    // The disc's own extent changes the mean cosine by a few 1e-6 only.
    EXPECT_NEAR(v.eyeIlluminanceLx, 80000 * std::cos(30 * kDeg), 80000 * 1e-4);
    // Its luminance and solid angle give the same illuminance: L omega = E_n.
    EXPECT_NEAR(v.luminanceCdM2 * v.solidAngleSr, 80000, 80000 * 1e-4);
    EXPECT_TRUE(v.blocker.empty());
}

TEST(SunView, PaneTransmitsTheFresnelFactorOfEachFace) {
    SceneDescription d;
    d.camera = eyeLookingUp(16);
    d.materials = {Material::dielectric(1.52f)};
    d.objects = {pane(1.0, 0)};
    d.lights = {sunLight(sunAt(50), 60000)};
    const sun::SunView v = view(d);
    const double t = 1 - fresnelDielectric(static_cast<float>(std::cos(50 * kDeg)), 1.52f);
    EXPECT_DOUBLE_EQ(v.visibleFraction, 1.0);
    EXPECT_NEAR(v.transmittance, t * t, 1e-4);
    EXPECT_NEAR(v.eyeIlluminanceLx, 60000 * t * t * std::cos(50 * kDeg), 60000 * 2e-4);
}

TEST(SunView, EdgeThroughTheDiscCentreHidesHalfAndIsNamed) {
    // An opaque half-plane (x > 0) 10 m up; the sun straight up: its centre on the edge.
    SceneDescription d;
    d.camera = eyeLookingUp(16);
    d.materials = {Material::diffuse(Rgb(0.5f))};
    d.objects = {rectangle({0, -50, 10}, {50, 0, 0}, {0, 100, 0}, 0, "awning")};
    d.lights = {sunLight({0, 0, 1}, 100000)};
    const sun::SunView v = view(d);
    // 32 x 32 strata of equal solid angle; an edge crosses about 32 of them.
    EXPECT_NEAR(v.visibleFraction, 0.5, 1.0 / 32);
    EXPECT_NEAR(v.eyeIlluminanceLx, 100000 * v.visibleFraction, 100000 * 1e-4);
    EXPECT_EQ(v.blocker, "awning");
    // The open half's mean direction leans away from the awning, to -x.
    EXPECT_LT(v.direction.x, 0.f);
}

TEST(SunView, SunBehindTheEyeGivesNoEyeIlluminance) {
    const sun::SunView v = openSky(sunAt(120), 50000);
    EXPECT_DOUBLE_EQ(v.visibleFraction, 1.0);
    EXPECT_NEAR(v.angleFromViewDeg, 120, 1e-3);
    EXPECT_EQ(v.eyeIlluminanceLx, 0.0);
}

TEST(SunView, FisheyeWithoutTheDiscPlusTheDiscEqualsTheFisheyeWithIt) {
    // Sky, sun and a glass pane in front of the eye. A large sun (6°, about one pixel of this
    // 32-pixel fisheye) lets the render find the disc often enough to converge in a test.
    SceneDescription d;
    d.camera = eyeLookingUp(32);
    d.materials = {Material::dielectric(1.52f)};
    d.objects = {pane(1.0, 0)};
    d.lights = {sunLight(sunAt(35), 50000, 6.0), uniformSky(2000)};
    RenderSettings rs;
    rs.method = "pt";
    rs.phases = 32;
    rs.samplesPerPhase = 64;
    rs.seed = 3;
    const analysis::GlareOptions go;
    double seWith, seWithout;
    const double withDisc = fisheyeEv(*Scene::build(d), rs, go, &seWith);
    SceneDescription hidden = d;
    hidden.cameraSeesSunDisc = false;
    const auto scene = Scene::build(hidden);
    const sun::SunView v = sun::viewSun(*scene, *sun::findSun(*scene), scene->camera().position(),
                                        scene->camera().frame().n);
    analysis::GlareOptions withSun = go;
    const Vec3 dl = scene->camera().frame().toLocal(v.direction);
    withSun.discs = {{Vec3d{dl.x, dl.y, dl.z}, v.luminanceCdM2, v.solidAngleSr}};
    const double added = fisheyeEv(*scene, rs, withSun, &seWithout);
    // The pane's inner reflections (T R R T, 0.15 % of the beam) are in the render only.
    const double sigma = std::hypot(seWith, seWithout);
    EXPECT_GT(v.eyeIlluminanceLx, 0.5 * withDisc);  // the sun dominates: the test has teeth
    EXPECT_NEAR(added, withDisc, 4 * sigma + 0.002 * withDisc)
        << "sigma " << sigma << ", sun " << v.eyeIlluminanceLx;
    // The disc's own error is nil: the render without it is far less noisy.
    EXPECT_LT(seWithout, 0.5 * seWith);
}

TEST(SunView, TheSunsMirrorImageStaysInTheImageWithoutTheDisc) {
    // The sun behind the eye, 30° off the axis; a mirror (R = 0.8) 2 m ahead sends its image
    // back into the fisheye. Hiding the disc hides only the direct view, so the two renders
    // are the same image, and its Ev is R E_n cos 30°.
    SceneDescription d;
    d.camera = eyeLookingUp(32);
    d.materials = {Material::mirror(Rgb(0.8f))};
    d.objects = {rectangle({-50, -50, 2}, {0, 100, 0}, {100, 0, 0}, 0, "mirror")};
    d.lights = {sunLight({std::sin(30 * kDeg), 0, -std::cos(30 * kDeg)}, 40000, 6.0)};
    RenderSettings rs;
    rs.method = "pt";
    rs.phases = 16;
    rs.samplesPerPhase = 64;
    const analysis::GlareOptions go;
    double ev[2], se = 0;
    for (int hide = 0; hide < 2; ++hide) {
        SceneDescription e = d;
        e.cameraSeesSunDisc = hide == 0;
        ev[hide] = fisheyeEv(*Scene::build(e), rs, go, &se);
    }
    EXPECT_EQ(ev[1], ev[0]);
    const double expected = 0.8 * 40000 * std::cos(30 * kDeg);
    // 1 %: the fisheye's quadrature of cos(theta) at pixel centres, pixels of 5.6°.
    EXPECT_NEAR(ev[0], expected, 4 * se + 0.01 * expected) << "se " << se;
}
