// Site-based sun and sky through the scene file, rendered: a diffuse horizontal plane must
// receive the model's illuminances (E = integral of L cos theta over the sky, and the sun's
// direct normal illuminance times cos zenith).
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/error.h"
#include "imphoton/io/scene_json.h"
#include "imphoton/render/renderer.h"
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
    io::SceneFile sf = io::parseScene(planeScene(env), "scene.json", ".", {});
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
            io::parseScene(planeScene(env), "scene.json", ".", {});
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
    // 23:00 in Munich in June: the sun is below the horizon; a 1e-3 cd/m² night sky remains.
    const auto r = renderPlane(
        R"({"site": {"latitude": 48.14, "longitude": 11.58, "time": "2026-06-21T23:00:00+02:00"},
                                   "sky": "cie-clear"})",
        4);
    expectWithin(r, 0.5 * 1e-3, "night");
}
