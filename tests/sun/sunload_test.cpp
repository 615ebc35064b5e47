// Sun-load on a receiver (sun/sunload.h) against geometric optics: a flat mirror sends
// R E_n cos(theta) onto a receiver facing it; a concave mirror concentrates the beam on a
// receiver before its focus by the ratio of the aperture to the beam's cross-section there,
// times R. Each within the estimate's own standard error (4 sigma) and 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "imphoton/sun/sunload.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A receiver facing down (-z), centred at c, of half sizes hu (x) and hv (y).
sun::Receiver downwardReceiver(Vec3 c, float hu, float hv, uint32_t material, int bins) {
    sun::Receiver rx;
    rx.centre = c;
    rx.axisU = {1, 0, 0};
    rx.axisV = {0, -1, 0};  // (1,0,0) x (0,-1,0) = -z: the front faces down
    rx.halfU = hu;
    rx.halfV = hv;
    rx.material = material;
    rx.binsU = rx.binsV = bins;
    return rx;
}

// The eye of the scene at the world origin: render coordinates are world coordinates.
CameraDesc originCamera() {
    return lookDown({0, 0, 0}, 40, 8, 8);
}

// Mirror R = 0.85 in z = 0 and a 0.5 m receiver facing down 1 m above (material 1), with
// any further objects.
std::unique_ptr<Scene> flatMirrorScene(std::vector<ObjectDesc> more = {}) {
    SceneDescription d;
    d.camera = originCamera();
    d.materials = {Material::mirror(Rgb(0.85f)), Material::diffuse(Rgb(0.5f))};
    d.objects = {rectangle({-3, -3, 0}, {6, 0, 0}, {0, 6, 0}, 0, "mirror"),
                 rectangle({-0.25, 0.25, 1}, {0.5, 0, 0}, {0, -0.5, 0}, 1, "receiver")};
    for (ObjectDesc& o : more) d.objects.push_back(std::move(o));
    return Scene::build(d);
}

}  // namespace

TEST(Sunload, FlatMirrorSendsReflectanceTimesNormalIlluminanceTimesCosine) {
    // The sun 30° from the zenith in the x-z plane. The receiver's shadow on the mirror (centred at
    // x = -0.58) and the mirror patch that lights it (x = +0.58) do not overlap.
    const auto scene = flatMirrorScene();
    const sun::Receiver rx = downwardReceiver({0, 0, 1}, 0.25f, 0.25f, 1, 4);
    const sun::Aim aim{{0.3f, 0, 0.5f}, 1.2f};
    const Vec3 toSun(std::sin(30 * kDeg), 0, std::cos(30 * kDeg));
    sun::LoadSettings s;
    s.photons = 400000;
    const sun::ReceiverLoad load = sun::sunOnReceiver(*scene, rx, aim, toSun, s, 0);
    const double expected = 0.85 * std::cos(30 * kDeg);
    EXPECT_GT(load.hits, 10000u);
    EXPECT_NEAR(load.mean, expected, 4 * load.meanStdErr + 0.02 * expected)
        << "stderr " << load.meanStdErr;
    EXPECT_LT(load.meanStdErr, 0.01 * expected);
    // Uniform: every bin is the same irradiance.
    for (size_t b = 0; b < load.bins.size(); ++b)
        EXPECT_NEAR(load.bins[b], expected, 4 * load.binStdErr[b] + 0.02 * expected) << "bin " << b;
}

TEST(Sunload, ConcaveMirrorConcentratesByApertureOverBeamSection) {
    // A spherical mirror (radius of curvature 10 m, focal length f = 5 m) cut off its axis:
    // x in [0.2, 0.4], y in [-0.1, 0.1]. The sun on the axis. At height d = 3 m (before the
    // focus) the converging beam is the aperture scaled by (f - d) / f = 0.4 about the axis —
    // x in [0.08, 0.16], y in [-0.04, 0.04] — beside the incoming beam, so the receiver
    // there shades nothing. Geometric optics: irradiance R (f / (f - d))² = 6.25 R in the
    // beam (spherical aberration shifts the focus by h² / 4Rc = 4 mm: 0.2 %).
    const double rc = 10, f = rc / 2, dz = 3, R = 0.9;
    MeshD m;
    const int n = 40;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = 0.2 + 0.2 * i / n, y = -0.1 + 0.2 * j / n;
            const double z = rc - std::sqrt(rc * rc - x * x - y * y);
            m.positions.push_back({x, y, z});
            const Vec3d nrm = normalize(Vec3d{0, 0, rc} - Vec3d{x, y, z});
            m.normals.push_back(Vec3(static_cast<float>(nrm.x), static_cast<float>(nrm.y),
                                     static_cast<float>(nrm.z)));
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, e = c + 1;
            m.triangles.push_back({a, b, e});
            m.triangles.push_back({a, e, c});
        }
    ObjectDesc mirror;
    mirror.name = "concave";
    mirror.mesh = std::move(m);
    mirror.material = 0;
    SceneDescription d;
    d.camera = originCamera();
    d.materials = {Material::mirror(Rgb(static_cast<float>(R))), Material::diffuse(Rgb(0.5f))};
    d.objects = {std::move(mirror),
                 rectangle({0.06, 0.06, dz}, {0.12, 0, 0}, {0, -0.12, 0}, 1, "receiver")};
    const auto scene = Scene::build(d);
    // 12 x 12 bins of 1 cm: the beam covers bins 2..9 in x and 2..9 in y; the inner 6 x 6 lie
    // wholly inside it.
    const sun::Receiver rx = downwardReceiver({0.12f, 0, float(dz)}, 0.06f, 0.06f, 1, 12);
    const sun::Aim aim{{0.3f, 0, 0.01f}, 0.15f};
    sun::LoadSettings s;
    s.photons = 400000;
    const sun::ReceiverLoad load = sun::sunOnReceiver(*scene, rx, aim, {0, 0, 1}, s, 0);

    const double concentration = R * (f / (f - dz)) * (f / (f - dz));
    double sum = 0, var = 0;
    int count = 0;
    for (int v = 3; v <= 8; ++v)
        for (int u = 3; u <= 8; ++u) {
            sum += load.bins[v * 12 + u];
            var += load.binStdErr[v * 12 + u] * load.binStdErr[v * 12 + u];
            ++count;
        }
    const double inner = sum / count, innerErr = std::sqrt(var) / count;
    EXPECT_NEAR(inner, concentration, 4 * innerErr + 0.02 * concentration) << "stderr " << innerErr;
    EXPECT_NEAR(load.peak, concentration, 4 * load.peakStdErr + 0.1 * concentration);
    // Flux: everything the aperture takes in (0.04 m², normal to the beam) lands on the
    // receiver times R.
    const double flux = load.mean * rx.area();
    EXPECT_NEAR(flux, R * 0.04, 4 * load.meanStdErr * rx.area() + 0.02 * R * 0.04);
}

TEST(Sunload, PathTracingFromTheReceiverAgreesWithThePhotons) {
    // The flat mirror of the first test, with a 5° sun so that paths from the receiver find
    // it often enough: both estimators are unbiased, so they agree within their errors.
    const auto scene = flatMirrorScene();
    const sun::Receiver rx = downwardReceiver({0, 0, 1}, 0.25f, 0.25f, 1, 2);
    const Vec3 toSun(std::sin(30 * kDeg), 0, std::cos(30 * kDeg));
    sun::LoadSettings s;
    s.angularDiameterDeg = 5;
    const sun::ReceiverLoad pt =
        sun::traceSunOnReceiverByPathTracing(*scene, rx, toSun, s, 0, 0, 400000).load(rx);
    const sun::ReceiverLoad ph =
        sun::traceSunOnReceiver(*scene, rx, {{0.3f, 0, 0.5f}, 1.2f}, toSun, s, 0, 0, 100000)
            .load(rx);
    EXPECT_GT(pt.hits, 500u);
    EXPECT_NEAR(pt.mean, ph.mean, 4 * std::hypot(pt.meanStdErr, ph.meanStdErr))
        << pt.meanStdErr << " " << ph.meanStdErr;
    // Against the closed form too (the 5° disc's extent moves the mean cosine by 0.1 %).
    EXPECT_NEAR(pt.mean, 0.85 * std::cos(30 * kDeg), 4 * pt.meanStdErr + 0.002);
}

TEST(Sunload, AnOccluderOutsideTheAimedSphereStillShades) {
    // The flat mirror again, with an opaque plate 20 m up toward the sun, far outside the
    // sphere the photons are aimed at: it shades the mirror patch that lights the receiver.
    const Vec3 toSun(std::sin(30 * kDeg), 0, std::cos(30 * kDeg));
    const Vec3d c = Vec3d{0.58, 0, 0} + Vec3d{toSun.x, toSun.y, toSun.z} * 20.0;
    const auto scene =
        flatMirrorScene({rectangle(c + Vec3d{-2, 2, 0}, {4, 0, 0}, {0, -4, 0}, 1, "awning")});
    const sun::Receiver rx = downwardReceiver({0, 0, 1}, 0.25f, 0.25f, 1, 2);
    sun::LoadSettings s;
    s.photons = 50000;
    const sun::ReceiverLoad load =
        sun::sunOnReceiver(*scene, rx, {{0.3f, 0, 0.5f}, 1.2f}, toSun, s, 0);
    EXPECT_EQ(load.hits, 0u);
}
