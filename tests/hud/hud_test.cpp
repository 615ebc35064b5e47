// The parametric HUD: its optics design (mirror equation, the traced chain), impossible
// parameters (exact messages), and rendered physics — the symbol's luminance is the LED
// luminance times the optics' factor (mirror reflectances x windshield reflection), the
// spot is the black level of it, both linear in the LED luminance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "imphoton/core/error.h"
#include "imphoton/hud/hud_metrics.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/materials/fresnel.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scenefile/scene_file.h"
#include "imphoton/study/study.h"
#include "support/stats.h"

using namespace imphoton;

namespace {

// The HUD alone (environment channel off) with a picture and LED luminance.
std::string hudScene(const std::string& pgu, const std::string& extraHud = "",
                     const std::string& view = R"({"fov_deg": 10, "width": 120, "height": 60})") {
    return R"({"hud": {"view": )" + view + R"(, "pgu": )" + pgu + extraHud +
           R"(}, "render": {"method": "pt", "seed": 3}})";
}

scenefile::SceneFile load(const std::string& text) {
    return scenefile::parseScene(text, "hud.json", ".", {});
}

std::string errorOf(const std::string& text) {
    try {
        scenefile::SceneFile sf = load(text);
        auto scene = Scene::build(sf.scene);
        hud::verifyHud(*scene, *sf.hud, "hud.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

Film renderHud(const scenefile::SceneFile& sf, int phases) {
    auto scene = Scene::build(sf.scene);
    RenderSettings s = sf.render;
    s.phases = phases;
    s.samplesPerPhase = 8;
    return render(*scene, s).film;
}

}  // namespace

TEST(HudOptics, MirrorEquationAndCentralRay) {
    hud::HudParams p;
    const hud::HudOptics o = hud::designOptics(p);
    // Coddington's equations for the oblique sphere: powers 2/(R cos theta) in the plane of
    // incidence and 2 cos theta / R across it; the mean of the two image vergences at the eye is
    // that of the asked distance. s_o = fold + LCD distance; the mirror lies windshield +
    // concave distance from the eye.
    const double so = p.foldDistance + p.pguDistance;
    const double toMirror = p.windshieldDistance + p.concaveDistance;
    const double cosTheta = std::cos(o.concaveIncidenceDeg * std::numbers::pi / 180);
    const double power = 2 / o.radiusOfCurvature;
    const double mean = 0.5 * (hud::imageVergenceAtEye(so, toMirror, power / cosTheta) +
                               hud::imageVergenceAtEye(so, toMirror, power * cosTheta));
    EXPECT_NEAR(mean, -1 / p.virtualImageDistance, 1e-9);
    EXPECT_NEAR(o.radiusOfCurvature, 2 * o.focalLength, 1e-12);
    // The vergence at the eye of a thin mirror: -1/(s_o + d) without power, the mirror
    // equation's image moved by d with it.
    EXPECT_NEAR(hud::imageVergenceAtEye(0.2, 1.0, 0), -1 / 1.2, 1e-12);
    EXPECT_NEAR(hud::imageVergenceAtEye(0.2, 1.0, 1 / 0.3), -1 / (1.0 + 0.6), 1e-12);
    // The incidence on the concave mirror: half the angle between the beam from the windshield
    // and the beam to the fold mirror.
    auto central = hud::traceChain(o, o.eyeCentre, o.viewDir);
    ASSERT_TRUE(central.has_value());
    const Vec3d in = normalize(central->onConcave - central->onWindshield);
    const Vec3d out = normalize(central->onFold - central->onConcave);
    // (to the chain's precision: its hit points agree with the parts' centres to 1e-9 m)
    EXPECT_NEAR(std::acos(dot(in * -1.0, out)) / 2 * 180 / std::numbers::pi, o.concaveIncidenceDeg,
                1e-6);
    // The central ray reaches each part at its centre, and the windshield at 90 - (rake - look
    // down) degrees.
    auto c = hud::traceChain(o, o.eyeCentre, o.viewDir);
    ASSERT_TRUE(c.has_value());
    EXPECT_LT(length(c->onConcave - o.concave.centre), 1e-9);
    EXPECT_LT(length(c->onFold - o.fold.centre), 1e-9);
    EXPECT_LT(length(c->onPgu - o.pgu.centre), 1e-9);
    EXPECT_NEAR(o.incidenceDeg, 90 - (p.rakeDeg - p.lookDownDeg), 1e-9);
    // The LCD is sized from the traced field of view: the eye-centre rays to the corners of
    // the virtual image land on its corners.
    for (int a : {-1, 1})
        for (int b : {-1, 1}) {
            auto k = hud::traceChain(
                o, o.eyeCentre,
                hud::viewDirection(o, a * p.imageFovHDeg / 2, b * p.imageFovVDeg / 2));
            ASSERT_TRUE(k.has_value());
            const Vec3d d = k->onPgu - o.pgu.centre;
            EXPECT_LE(std::abs(dot(d, o.pgu.axisU)), o.pgu.halfU * (1 + 1e-9));
            EXPECT_LE(std::abs(dot(d, o.pgu.axisV)), o.pgu.halfV * (1 + 1e-9));
        }
}

TEST(HudOptics, FresnelOfTheWindshield) {
    // The renderer's Fresnel (materials/fresnel.h), which the windshield and the HUD's optics
    // factor both use.
    // Fresnel's equations, n = 1.52: 4.26 % at normal incidence, 9.25 % at 60°, 12.40 % at 65°.
    EXPECT_NEAR(fresnelDielectric(1.f, 1.52f), 0.0426, 5e-5);
    EXPECT_NEAR(fresnelDielectric(std::cos(60 * kPi / 180), 1.52f), 0.0925, 5e-5);
    EXPECT_NEAR(fresnelDielectric(std::cos(65 * kPi / 180), 1.52f), 0.1240, 5e-5);
}

TEST(HudParameters, ImpossibleOnesAreClearErrors) {
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "eye": {"position": [0, 0, 1.6]})")),
        "hud.json: hud.eye.position: the eye (z = 1.600 m) must be inside the car: between "
        "the dashboard top (0.980 m) and the roof (1.450 m), 5 cm clear of both");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "virtual_image": {"distance": 2.0})")),
        "hud.json: hud.virtual_image.distance: 2.000 m puts the virtual image inside the "
        "car: the hood ends 2.213 m ahead of the eye");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "virtual_image": {"distance": 1.3})")),
        "hud.json: hud.virtual_image.distance: 1.300 m is too short for this layout: it "
        "must exceed the unfolded path eye - windshield - concave mirror - fold mirror - "
        "LCD (1.443 m) for a magnified virtual image");
    EXPECT_EQ(errorOf(hudScene(R"({"led_luminance": 100})",
                               R"(, "optics": {"pgu_beam_elevation_deg": 10})")),
              "hud.json: hud.optics: the beam from the eyebox to the LCD is cut between the "
              "concave mirror and the fold mirror by 'hud.lcd': the mirrors, the LCD or the "
              "dashboard opening are in each other's way");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "optics": {"fold_distance": 0.08})")),
        "hud.json: hud.optics: the beam from the eyebox to the LCD is cut between the "
        "windshield and the concave mirror by 'hud.fold_mirror': the mirrors, the LCD or the "
        "dashboard opening are in each other's way");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "optics": {"concave_distance": 0.2})")),
        "hud.json: hud.optics.concave_distance: the concave mirror reaches above the "
        "dashboard top (z = 1.026 m > 0.980 m)");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})", R"(, "windshield": {"wedge_mrad": 0.5})")),
        "hud.json: hud.windshield.wedge_mrad: needs \"model\": \"wedge\" (the model is "
        "'slab')");
    EXPECT_EQ(
        errorOf(hudScene(R"({"led_luminance": 100})",
                         R"(, "optics": {"concave_shape": "flat"}, )"
                         R"("virtual_image": {"distance": 2.5}, "car": {"hood_length": 0.2})")),
        "hud.json: hud.virtual_image.distance: a flat projection mirror puts the virtual "
        "image at the unfolded path eye - windshield - mirror - fold mirror - LCD (1.430 m): "
        "omit the key or give that distance");
    EXPECT_EQ(errorOf(hudScene(R"({"led_luminance": 100})",
                               R"(, "optics": {"concave_shape": "toroidal"})")),
              "hud.json: hud.optics.concave_shape: must be 'spherical' or 'flat', got 'toroidal'");
    EXPECT_EQ(errorOf(hudScene(R"({"contrast_ratio": 0.5})")),
              "hud.json: hud.pgu.contrast_ratio: must be >= 1");
    EXPECT_EQ(errorOf(hudScene(R"({"symbols": "smiley"})")),
              "hud.json: unknown symbols 'smiley' (expected speed-arrow, full-white or "
              "full-black)");
    EXPECT_EQ(errorOf(hudScene(R"({"led": 5})")), "hud.json: hud.pgu.led: unknown key");
    EXPECT_EQ(errorOf(hudScene(R"({"polarization": "circular"})")),
              "hud.json: hud.pgu.polarization: must be \"s\", \"p\", \"unpolarized\" or an "
              "angle in degrees from s");
    EXPECT_EQ(errorOf(hudScene(R"({"polarization": 200})")),
              "hud.json: hud.pgu.polarization: must be in [-180, 180] degrees from s");
    EXPECT_EQ(errorOf(hudScene(
                  "{}", R"(, "windshield": {"model": "coated", "p_film_reflectance": 0.2})")),
              "hud.json: hud.windshield.p_film_reflectance: needs a glass windshield (\"model\": "
              "\"slab\" or \"wedge\"), not 'coated'");
    EXPECT_EQ(errorOf(hudScene("{}", R"(, "windshield": {"p_film_reflectance": 1})")),
              "hud.json: hud.windshield.p_film_reflectance: must be in [0, 1)");
    EXPECT_EQ(errorOf(hudScene("{}", R"(, "eye": {"sunglasses": {"axis": [0, 0, 0]}})")),
              "hud.json: hud.eye.sunglasses.axis: must not be zero");
    EXPECT_EQ(errorOf(hudScene("{}", R"(, "eye": {"sunglasses": "yes"})")),
              "hud.json: hud.eye.sunglasses: must be true, false, an axis [x, y, z] or "
              "{\"axis\", \"transmittance\", \"extinction_ratio\"}");
    EXPECT_EQ(errorOf(hudScene("{}", R"(, "eye": {"sunglasses": [0, 0, 0]})")),
              "hud.json: hud.eye.sunglasses: must not be a zero axis");
    EXPECT_EQ(errorOf(R"({"hud": {}, "camera": {"position": [0, 0, 1]}})"),
              "hud.json: camera: not allowed with a 'hud' block (the driver's eye is the camera; "
              "set hud.view and hud.eye instead)");
}

// The symbol as rendered equals the LED luminance times the optics' factor, per pixel
// (mirror reflectances x the windshield's inner-surface Fresnel reflection plus its ghost), in
// the HUD's polarization state. Returns the mean expected factor.
double expectSymbolIsLedTimesOptics(const std::string& extraPgu, const std::string& extraHud) {
    const scenefile::SceneFile sf = load(
        hudScene(R"({"led_luminance": 5000, "symbols": "full-white")" + extraPgu + "}", extraHud));
    auto scene = Scene::build(sf.scene);
    hud::verifyHud(*scene, *sf.hud, "hud.json");
    const hud::HudRegions reg = hud::traceRegions(*scene, *sf.hud);
    EXPECT_GT(reg.symbolPixels, 400);  // enough pixels for the region's statistics
    const Film film = renderHud(sf, 12);
    double expected = 0;
    int n = 0;
    for (size_t i = 0; i < reg.symbol.size(); ++i)
        if (reg.symbol[i]) expected += 5000.0 * reg.chainFactor[i], ++n;
    expected /= n;
    const auto got = test::regionMean(film, [&](int x, int y) {
        return reg.symbol[static_cast<size_t>(y) * reg.width + x] != 0;
    });
    // The issue's criterion (5 %) and the render's own error (4 SE).
    EXPECT_NEAR(got.mean, expected, 0.05 * expected) << extraPgu << extraHud;
    EXPECT_NEAR(got.mean, expected, 4 * got.stdErr + 1e-3 * expected) << extraPgu << extraHud;
    return expected / 5000;
}

TEST(HudRender, SymbolLuminanceIsLedTimesOptics) {
    // The default, an s-polarized LCD: 0.9 x 0.9 x (R_s + (1 - R_s)² R_s (1 + R_s² + ...)) at
    // about 64.5°: the inner surface, the ghost and the light reflected back and forth in the
    // glass, whose further ghosts (2 % of the first two images for s light) overlap the first
    // on a full-white picture.
    const double incidence = 64.5 * kPi / 180;
    const FresnelSP r = fresnelDielectricSP(std::cos(incidence), 1.52);
    auto slab = [](double R) { return 0.81 * (R + (1 - R) * (1 - R) * R / (1 - R * R)); };
    EXPECT_NEAR(expectSymbolIsLedTimesOptics("", ""), slab(r.s), 0.01);
    EXPECT_NEAR(expectSymbolIsLedTimesOptics(R"(, "polarization": "p")", ""), slab(r.p), 0.003);
    // Unpolarized: the renderer's scalar path, with the unpolarized Fresnel reflectance.
    const double R = fresnelDielectric(std::cos(64.5f * kPi / 180), 1.52f);
    EXPECT_NEAR(expectSymbolIsLedTimesOptics(R"(, "polarization": "unpolarized")", ""), slab(R),
                0.01);
    // E at 45° from s: the mean of the two states.
    EXPECT_NEAR(expectSymbolIsLedTimesOptics(R"(, "polarization": 45)", ""),
                (slab(r.s) + slab(r.p)) / 2, 0.01);
}

TEST(HudRender, PolarizedSunglassesDimTheSPolarizedHud) {
    // Sunglasses passing vertical E (transmittance 0.8, extinction ratio 20): the s light of the
    // HUD, horizontal, passes only 0.8 / 20 of itself; p light would pass 0.8.
    const double incidence = 64.5 * kPi / 180;
    const FresnelSP r = fresnelDielectricSP(std::cos(incidence), 1.52);
    auto slab = [](double R) { return 0.81 * (R + (1 - R) * (1 - R) * R / (1 - R * R)); };
    const std::string glasses =
        R"(, "eye": {"sunglasses": {"axis": [0, 0, 1], "transmittance": 0.8, "extinction_ratio": 20}})";
    EXPECT_NEAR(expectSymbolIsLedTimesOptics("", glasses), slab(r.s) * 0.8 / 20, 0.002);
    EXPECT_NEAR(expectSymbolIsLedTimesOptics(R"(, "polarization": "p")", glasses), slab(r.p) * 0.8,
                0.003);
}

TEST(HudRender, PFilmReflectsThePPolarizedHud) {
    // A p film of reflectance 0.2 midway in the glass: p light gets R_p + (1 - R_p)² (0.2 +
    // 0.8² R_p) of the windshield; s light passes the film and sees the bare glass.
    const double incidence = 64.5 * kPi / 180;
    const FresnelSP r = fresnelDielectricSP(std::cos(incidence), 1.52);
    const std::string film = R"(, "windshield": {"p_film_reflectance": 0.2})";
    const double Rp = r.p, Rs = r.s;
    EXPECT_NEAR(expectSymbolIsLedTimesOptics(R"(, "polarization": "p")", film),
                0.81 * (Rp + (1 - Rp) * (1 - Rp) * (0.2 + 0.64 * Rp)), 0.005);
    EXPECT_NEAR(expectSymbolIsLedTimesOptics("", film),
                0.81 * (Rs + (1 - Rs) * (1 - Rs) * Rs / (1 - Rs * Rs)), 0.01);
}

// The coated combiner has no ghost: its factor is exactly R_concave R_fold R_coating.
TEST(HudRender, CoatedCombinerFactor) {
    const scenefile::SceneFile sf = load(hudScene(
        R"({"led_luminance": 1000, "symbols": "full-white"})",
        R"(, "windshield": {"model": "coated", "reflectance": 0.25, "transmittance": 0.7})"));
    auto scene = Scene::build(sf.scene);
    const hud::HudRegions reg = hud::traceRegions(*scene, *sf.hud);
    const Film film = renderHud(sf, 8);
    const auto got = test::regionMean(film, [&](int x, int y) {
        return reg.symbol[static_cast<size_t>(y) * reg.width + x] != 0;
    });
    const double expected = 1000 * 0.9 * 0.9 * 0.25;
    EXPECT_NEAR(got.mean, expected, 4 * got.stdErr + 1e-3 * expected);
}

// The spot is the black level of the LED luminance through the same optics, and both scale
// with the LED luminance: halving the contrast ratio doubles the spot, not the symbol.
TEST(HudRender, SpotScalesWithLedAndBlackLevel) {
    auto spotAndSymbol = [](const std::string& pgu) {
        // 5 arcmin pixels: the symbols' strokes keep an interior.
        const scenefile::SceneFile sf =
            load(hudScene(pgu, "", R"({"fov_deg": 8, "width": 200, "height": 96})"));
        auto scene = Scene::build(sf.scene);
        const hud::HudRegions reg = hud::traceRegions(*scene, *sf.hud);
        const Film film = renderHud(sf, 8);
        auto mean = [&](const std::vector<uint8_t>& m) {
            return test::regionMean(
                film, [&](int x, int y) { return m[static_cast<size_t>(y) * reg.width + x] != 0; });
        };
        return std::pair{mean(reg.spot), mean(reg.symbol)};
    };
    const auto [spot1, sym1] = spotAndSymbol(R"({"led_luminance": 10000, "contrast_ratio": 1000})");
    const auto [spot2, sym2] = spotAndSymbol(R"({"led_luminance": 10000, "contrast_ratio": 500})");
    const auto [spot3, sym3] = spotAndSymbol(R"({"led_luminance": 2500, "contrast_ratio": 1000})");
    ASSERT_GT(spot1.pixels, 400u);
    ASSERT_GT(sym1.pixels, 30u);
    // Spot / symbol = black level (1/1000), both seen through the same optics.
    EXPECT_NEAR(spot1.mean / sym1.mean, 1e-3,
                4e-3 * std::hypot(spot1.stdErr / spot1.mean, sym1.stdErr / sym1.mean) + 3e-5);
    auto ratioSe = [](const test::RegionEstimate& a, const test::RegionEstimate& b) {
        return a.mean / b.mean * std::hypot(a.stdErr / a.mean, b.stdErr / b.mean);
    };
    EXPECT_NEAR(spot2.mean / spot1.mean, 2.0, 4 * ratioSe(spot2, spot1));
    EXPECT_NEAR(sym2.mean / sym1.mean, 1.0, 4 * ratioSe(sym2, sym1));
    EXPECT_NEAR(spot3.mean / spot1.mean, 0.25, 4 * ratioSe(spot3, spot1));
    EXPECT_NEAR(sym3.mean / sym1.mean, 0.25, 4 * ratioSe(sym3, sym1));
}

namespace {

// Four pixels: a symbol, a spot and two of background; the optics pass 0.1 of the LED to
// symbol and spot.
hud::HudRegions fourPixelRegions() {
    hud::HudRegions reg;
    reg.width = 4;
    reg.height = 1;
    reg.symbol = {1, 0, 0, 0};
    reg.spot = {0, 1, 0, 0};
    reg.background = {0, 0, 1, 1};
    reg.chainFactor = {0.1f, 0.1f, 0, 0};
    reg.symbolArcmin = 60;
    reg.spotArcmin = 200;
    return reg;
}

hud::HudParams ledAndContrast(double led, double contrastRatio) {
    hud::HudParams p;
    p.ledLuminance = led;
    p.contrastRatio = contrastRatio;
    return p;
}

}  // namespace

// The metrics' LED range follows from linearity: at the LED luminance where the spot starts
// to be noticed, its visibility level is the criterion.
TEST(HudMetrics, LedRangeIsConsistentWithVisibility) {
    const hud::HudRegions reg = fourPixelRegions();
    const hud::HudParams p = ledAndContrast(100, 1000);
    // World 1 cd/m² everywhere; symbol +10, spot +0.01 from the LED.
    const std::vector<float> Y = {11.f, 1.01f, 1.f, 1.f}, se(4, 0.f);
    const hud::HudMetrics m = hud::measureHud(Y, se, reg, p, 0, {}, {});
    EXPECT_NEAR(m.symbolPerLed, 0.1, 1e-7);
    EXPECT_NEAR(m.spotPerLed, 1e-4, 1e-10);
    EXPECT_NEAR(*m.symbolContrastRatio, 11 / 1.01, 1e-5);
    EXPECT_NEAR(*m.spotContrastRatio, 1.01, 1e-6);
    ASSERT_TRUE(m.ledMaxForSpot.has_value());
    hud::HudParams q = p;
    q.ledLuminance = *m.ledMaxForSpot;
    const double inc = 1e-4 * q.ledLuminance;
    const std::vector<float> Y2 = {static_cast<float>(1 + 0.1 * q.ledLuminance),
                                   static_cast<float>(1 + inc), 1.f, 1.f};
    const hud::HudMetrics m2 = hud::measureHud(Y2, se, reg, q, 0, {}, {});
    EXPECT_NEAR(m2.spotVl, 1.0, 1e-3);
    ASSERT_TRUE(m.ledMinForSymbol.has_value());
    EXPECT_LT(*m.ledMinForSymbol, *m.ledMaxForSpot);
}

// With the environment off the world's share of the symbol is ~0, and the render's noise can
// put the measured symbol a little below the LED's share: the symbol's LED range must not
// then start where that negative remainder is overcome.
TEST(HudMetrics, NoiseBelowTheLedShareDoesNotRaiseTheSymbolsLedMinimum) {
    const hud::HudRegions reg = fourPixelRegions();
    const hud::HudParams p = ledAndContrast(100, 1000);
    const float world = 1e-3f;
    const std::vector<float> exact = {world + 10.f, world + 0.01f, world, world},
                             noisy = {world + 9.8f, world + 0.0099f, world, world}, se(4, 0.f);
    const hud::HudMetrics a = hud::measureHud(exact, se, reg, p, 0, {}, {});
    const hud::HudMetrics b = hud::measureHud(noisy, se, reg, p, 0, {}, {});
    ASSERT_TRUE(a.ledMinForSymbol.has_value());
    ASSERT_TRUE(b.ledMinForSymbol.has_value());
    // Unclamped, the noisy symbol would need 0.2 / 0.1 = 2 cd/m² of LED just to reach zero;
    // clamped, it only loses the world's 0.001 cd/m² that the noise hid.
    EXPECT_LT(*a.ledMinForSymbol, 0.02);
    EXPECT_GE(*b.ledMinForSymbol, *a.ledMinForSymbol);
    EXPECT_LT(*b.ledMinForSymbol, 0.05);
}

// A study's observer wears polarized sunglasses in every condition, unless a condition says
// otherwise; a bad value names the key.
TEST(HudStudy, ObserverSunglassesReachEveryCondition) {
    const auto dir = std::filesystem::temp_directory_path() / "imphoton_hud_study_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "study.json").string();
    auto write = [&](const std::string& observer) {
        std::ofstream(path) << R"({"base": ")" IMPHOTON_DATA_DIR R"(/hud/hud.json", "observer": )"
                            << observer << R"(, "conditions": [{"name": "day"},
              {"name": "day, no sunglasses", "set": {"hud.eye.sunglasses": false}}]})";
    };
    write(R"({"sunglasses": {"axis": [0, 0, 1], "extinction_ratio": 50}})");
    const study::Study st = study::loadStudy(path);
    ASSERT_EQ(st.conditions.size(), 2u);
    auto params = [&](const study::StudyCondition& c) {
        return scenefile::parseScene(c.sceneText, c.label, st.baseDir, {}).hud->params;
    };
    const hud::HudParams worn = params(st.conditions[0]);
    EXPECT_TRUE(worn.sunglasses);
    EXPECT_DOUBLE_EQ(worn.sunglassesExtinction, 50);
    EXPECT_FALSE(params(st.conditions[1]).sunglasses);
    // Just an axis: ideal sunglasses along it.
    write(R"({"sunglasses": [1, 0, 1]})");
    const hud::HudParams tilted = params(study::loadStudy(path).conditions[0]);
    EXPECT_TRUE(tilted.sunglasses);
    EXPECT_NEAR(tilted.sunglassesAxis.x, std::sqrt(0.5), 1e-12);
    EXPECT_TRUE(std::isinf(tilted.sunglassesExtinction));
    write(R"({"sunglasses": "yes"})");
    try {
        study::loadStudy(path);
        FAIL() << "a bad observer.sunglasses was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      ": observer.sunglasses: must be true, false, an axis [x, y, z] or "
                      "{\"axis\", \"transmittance\", \"extinction_ratio\"}");
    }
    std::filesystem::remove_all(dir);
}
