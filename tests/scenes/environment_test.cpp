// Site-based sun and sky through the scene file, rendered: a diffuse horizontal plane must
// receive the model's illuminances (E = integral of L cos theta over the sky, and the sun's
// direct normal illuminance times cos zenith).
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/error.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scenefile/scene_file.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/solar_position.h"
#include "support/stats.h"

using namespace imphoton;

namespace {

std::string planeScene(const std::string& environment) {
    return R"({"camera": {"position": [0, 0, 2], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30,
                         "width": 16, "height": 16},
               "materials": {"grey": {"type": "diffuse", "reflectance": 0.5}},
               "objects": [{"shape": "rectangle", "corner": [-50, -50, 0], "u": [100, 0, 0], "v": [0, 100, 0],
                            "material": "grey"}],
               "environment": )" +
           environment + "}";
}

const char* kSite = R"("site": {"latitude": 48.14, "longitude": 11.58, "elevation": 520,
                                 "time": "2026-06-21T10:00:00+02:00"})";

test::RegionEstimate renderPlane(const std::string& env, int phases = 8) {
    scenefile::SceneFile sf = scenefile::parseScene(planeScene(env), "scene.json", ".", {});
    auto scene = Scene::build(sf.scene);
    RenderSettings s;
    s.method = "pt";
    s.phases = phases;
    s.samplesPerPhase = 16;
    const RenderResult r = render(*scene, s);
    EXPECT_EQ(r.droppedSamples, 0u);
    return test::regionMean(r.film, [](int, int) { return true; });
}

void expectWithin(const test::RegionEstimate& r, double exact, const char* what) {
    EXPECT_LE(std::fabs(r.mean - exact), 3 * r.stdErr + 1e-6 * exact)
        << what << ": " << r.mean << " +- " << r.stdErr << " vs " << exact;
    EXPECT_LE(std::fabs(r.mean - exact), 0.01 * exact) << what << ": " << r.mean << " vs " << exact;
}

sky::SolarPosition munichSun() {
    sky::Site s;
    s.latitudeDeg = 48.14;
    s.longitudeDeg = 11.58;
    s.elevationM = 520;
    return sky::solarPosition(sky::julianDay(sky::parseIso8601("2026-06-21T10:00:00+02:00")), s);
}

}  // namespace

TEST(Environment, OvercastSkyGivesItsHorizontalIlluminance) {
    const sky::SolarPosition p = munichSun();
    const double dhi =
        sky::diffuseHorizontalIlluminance(p.elevationDeg, sky::SkyCondition::Overcast);
    expectWithin(renderPlane(std::string("{") + kSite + R"(, "sky": "cie-overcast"})"),
                 0.5 * dhi / std::numbers::pi, "overcast");
}

TEST(Environment, ClearSkySunGivesItsDirectNormalIlluminance) {
    const sky::SolarPosition p = munichSun();
    const double dni =
        sky::directNormalIlluminance(p.zenithDeg, 1013.25, 172, 2.5, sky::SkyCondition::Clear);
    ASSERT_GT(dni, 50000);
    // Sun only (sky switched off): L = rho E_n cos(zenith) / pi.
    expectWithin(renderPlane(std::string("{") + kSite +
                             R"(, "sky": "cie-clear", "diffuse_horizontal_illuminance": 0,
                                                           "night_sky_luminance": 0})"),
                 0.5 * dni * std::cos(p.zenithDeg * std::numbers::pi / 180) / std::numbers::pi,
                 "sun");
}

TEST(Environment, ClearSkyAndSunTogether) {
    const sky::SolarPosition p = munichSun();
    const double dni =
        sky::directNormalIlluminance(p.zenithDeg, 1013.25, 172, 2.5, sky::SkyCondition::Clear);
    const double dhi = sky::diffuseHorizontalIlluminance(p.elevationDeg, sky::SkyCondition::Clear);
    const double e = dhi + dni * std::cos(p.zenithDeg * std::numbers::pi / 180);
    expectWithin(renderPlane(std::string("{") + kSite + R"(, "sky": "cie-clear"})", 16),
                 0.5 * e / std::numbers::pi, "sun + sky");
}

TEST(Environment, BadInputNamesTheKey) {
    auto msg = [](const std::string& env) {
        try {
            scenefile::parseScene(planeScene(env), "scene.json", ".", {});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(msg(R"({"site": {"latitude": 91, "longitude": 0, "time": "2026-06-21T12:00:00Z"}})"),
              "scene.json: environment.site: latitude: 91.000000 is outside [-90, 90] degrees");
    EXPECT_EQ(msg(R"({"site": {"latitude": 48, "longitude": 11, "time": "21.06.2026"}})"),
              "scene.json: environment.site: '21.06.2026' is not an ISO 8601 time (expected e.g. "
              "2026-06-21T08:30:00+02:00)");
    EXPECT_EQ(msg(std::string("{") + kSite + R"(, "sky": "cie-type-16"})"),
              "scene.json: environment.sky: CIE sky types are 1..15, got 'cie-type-16'");
    EXPECT_EQ(msg(std::string("{") + kSite + R"(, "sky": "sunny"})"),
              "scene.json: environment.sky: unknown sky 'sunny' (expected cie-clear, cie-overcast, "
              "cie-intermediate "
              "or cie-type-N)");
}

TEST(Environment, NightLeavesADarkSky) {
    // 23:00 in Munich in December: the sun is far below -18°; a 1e-3 cd/m² night sky remains.
    const auto r = renderPlane(
        R"({"site": {"latitude": 48.14, "longitude": 11.58, "time": "2026-12-21T23:00:00+01:00"},
                                   "sky": "cie-clear"})",
        4);
    expectWithin(r, 0.5 * 1e-3, "night");
}

TEST(Environment, SunInViewNextToADarkObjectConverges) {
    // The 0.533° sun disk (about 1.5e9 cd/m², smaller than a pixel here) in view beside a
    // surface of about 1 cd/m². No sample may be dropped, the error estimate must fall, and
    // the sun's pixels must hold its illuminance: sum of L * pixel solid angle = E_n.
    const sky::SolarPosition p = munichSun();
    const Vec3d s = p.directionEnu();
    char cam[512];
    std::snprintf(
        cam, sizeof cam,
        R"({"camera": {"position": [0, 0, 1.5], "look_at": [%f, %f, %f], "up": [0, 0, 1], "fov_deg": 20,
                                 "width": 48, "height": 48},)",
        s.x, s.y, 1.5 + s.z);
    const std::string text =
        std::string(cam) + R"(
        "materials": {"dark": {"type": "diffuse", "reflectance": 0.00005}},
        "objects": [{"shape": "rectangle", "corner": [-50, -50, 0], "u": [100, 0, 0], "v": [0, 100, 0], "material": "dark"},
                    {"shape": "sphere", "center": [)" +
        std::to_string(4 * s.x + 0.35) + ", " + std::to_string(4 * s.y) + ", " +
        std::to_string(1.5 + 4 * s.z) + R"(], "radius": 0.2, "material": "dark"}],
        "environment": {)" +
        kSite +
        R"(, "sky": "cie-clear", "diffuse_horizontal_illuminance": 0, "night_sky_luminance": 0}})";
    scenefile::SceneFile sf = scenefile::parseScene(text, "scene.json", ".", {});
    auto scene = Scene::build(sf.scene);
    RenderSettings st;
    st.method = "pt";
    st.phases = 24;
    st.samplesPerPhase = 16;
    const RenderResult r = render(*scene, st);
    EXPECT_EQ(r.droppedSamples, 0u);
    EXPECT_LT(r.phases.back().estimatedError, 0.8 * r.phases[3].estimatedError);
    // The dark sphere: rho E cos / pi of order 1 cd/m².
    const double dni =
        sky::directNormalIlluminance(p.zenithDeg, 1013.25, 172, 2.5, sky::SkyCondition::Clear);
    double eSun = 0, se2 = 0;
    const Camera& c = scene->camera();
    const double pixelOmega =
        c.pixelSolidAngle();  // the field is 20°: the centre value is within 1 % across
    for (size_t i = 0; i < 48 * 48; ++i) {
        if (r.film.meanY(i) > 1e6) {
            eSun += r.film.meanY(i) * pixelOmega;
            se2 += r.film.stdErrY(i) * r.film.stdErrY(i) * pixelOmega * pixelOmega;
        }
    }
    EXPECT_NEAR(eSun, dni, 3 * std::sqrt(se2) + 0.02 * dni);
}

TEST(Environment, TwilightFollowsTheSunBelowTheHorizon) {
    // 23:00 in Munich in June: the sun is still within 18° of the horizon (astronomical
    // twilight lasts all night at 48° N in midsummer), so the sky is brighter than the night.
    sky::Site site;
    site.latitudeDeg = 48.14;
    site.longitudeDeg = 11.58;
    const auto p =
        sky::solarPosition(sky::julianDay(sky::parseIso8601("2026-06-21T23:00:00+02:00")), site);
    ASSERT_LT(p.elevationDeg, -6);
    ASSERT_GT(p.elevationDeg, -18);
    const double e =
        sky::twilightHorizontalIlluminance(p.elevationDeg, sky::SkyCondition::Clear, 1e-3);
    EXPECT_GT(e, std::numbers::pi * 1e-3);
    EXPECT_LT(e, 3.4);
    const auto r = renderPlane(
        R"({"site": {"latitude": 48.14, "longitude": 11.58, "time": "2026-06-21T23:00:00+02:00"},
                                   "sky": "cie-clear"})",
        4);
    expectWithin(r, 0.5 * e / std::numbers::pi, "twilight");
    // Continuous at -18° and monotonic.
    EXPECT_NEAR(sky::twilightHorizontalIlluminance(-18.0, sky::SkyCondition::Clear, 1e-3),
                std::numbers::pi * 1e-3, 1e-9);
    EXPECT_LT(sky::twilightHorizontalIlluminance(-10.0, sky::SkyCondition::Clear, 1e-3),
              sky::twilightHorizontalIlluminance(-5.0, sky::SkyCondition::Clear, 1e-3));
}

TEST(Environment, ObjectsPlacedByLatitudeLongitudeAndHeight) {
    // A box 500 m north of the site (0.0045° of latitude at 48° is 500.1 m) and 30 m up.
    const std::string text = R"({"camera": {"position": [0, 0, 2], "look_at": [0, 1, 2]},
        "materials": {"w": {"type": "diffuse", "reflectance": 0.5}},
        "objects": [{"shape": "sphere", "center": [0, 0, 0], "radius": 5, "material": "w",
                     "geo": {"latitude": 48.1445, "longitude": 11.58, "height": 550}}],
        "environment": {"site": {"latitude": 48.14, "longitude": 11.58, "elevation": 520,
                                 "time": "2026-06-21T12:00:00+02:00"}, "sky": "cie-overcast"}})";
    const scenefile::SceneFile sf = scenefile::parseScene(text, "scene.json", ".", {});
    ASSERT_EQ(sf.scene.objects.size(), 1u);
    const Vec3d c = sf.scene.objects[0].center;
    EXPECT_NEAR(c.x, 0.0, 1e-6);
    EXPECT_NEAR(c.y, 500.1, 0.5);
    EXPECT_NEAR(c.z, 30.0, 0.1);  // minus the Earth's curvature over 500 m (2 cm)
}

TEST(Environment, RouteHeadingTurnsTheSceneLikeAnExplicitHeading) {
    auto sunOf = [](const std::string& extra) {
        const std::string text =
            std::string(R"({"camera": {"position": [0, 0, 2], "look_at": [0, 1, 2]},
            "environment": {)") +
            kSite + R"(, "sky": "cie-clear", )" + extra + "}}";
        const scenefile::SceneFile sf = scenefile::parseScene(text, "scene.json", ".", {});
        for (const LightDesc& l : sf.scene.lights)
            if (l.type == LightDesc::Type::Sun) return l.direction;
        return Vec3d{};
    };
    const Vec3d byRoute = sunOf(
        R"("route": [[48.137, 11.575], [48.140, 11.575], [48.140, 11.585]], "route_index": 1)");
    const Vec3d byHeading = sunOf(R"("vehicle_heading_deg": 89.996276)");
    EXPECT_NEAR(byRoute.x, byHeading.x, 1e-6);
    EXPECT_NEAR(byRoute.y, byHeading.y, 1e-6);
    EXPECT_NEAR(byRoute.z, byHeading.z, 1e-9);
    // Heading 90° (east): a sun in the south-east at 10:00 is ahead and to the right.
    EXPECT_GT(byHeading.x, 0.0);
    EXPECT_GT(byHeading.y, 0.0);
}
