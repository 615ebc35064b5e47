// Polarized light along specular chains (integrators/polarized_chain.h) rendered with the path
// tracer, against closed forms: a polarized emitter seen in a glass plane gives R_s L and R_p L
// (0°, 45°, Brewster's angle, the HUD's 64.5°), an unpolarized one seen through a camera
// analyzer R L / 2 for the analyzer's state, Malus's law between a polarized emitter and the
// analyzer, crossed states dark; the photon methods refuse polarized scenes for now.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "imphoton/core/error.h"
#include "imphoton/integrators/method_registry.h"
#include "imphoton/materials/fresnel.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scenefile/scene_file.h"
#include "support/stats.h"

using namespace imphoton;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string vec(double x, double y, double z) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << x << ", " << y << ", " << z << "]";
    return s.str();
}

// A glass plane z = 0 (n = 1.52), the camera 2 m from its centre at incidence theta in the YZ
// plane (the plane of incidence) with a 0.2° field (R_p is steep near Brewster's angle: a wider
// field would average it over the incidences it spans), and a 4 m square emitter of luminance
// 1 where the camera's reflected view lands, facing back. s is x; `emitterPolarization` and
// `polarizer` are JSON members or empty.
std::string reflectionScene(double thetaDeg, const std::string& emitterPolarization,
                            const std::string& polarizer) {
    const double s = std::sin(thetaDeg * kDeg), c = std::cos(thetaDeg * kDeg);
    // Reflected direction r = (0, s, c); the emitter's axes x and (0, -c, s) face -r.
    const double cx = 0, cy = 2.5 * s, cz = 2.5 * c;
    std::string emitter = R"({"type": "emitter", "luminance": 1)";
    if (!emitterPolarization.empty()) emitter += R"(, "polarization": )" + emitterPolarization;
    emitter += "}";
    std::string camera =
        R"({"position": )" + vec(0, -2 * s, 2 * c) +
        R"(, "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 0.2, "width": 16, "height": 16)";
    if (!polarizer.empty()) camera += R"(, "polarizer": )" + polarizer;
    camera += "}";
    return R"({"camera": )" + camera +
           R"(, "materials": {"glass": {"type": "dielectric", "ior": 1.52}, "lamp": )" + emitter +
           R"(}, "objects": [{"shape": "rectangle", "corner": [-50, -50, 0], "u": [100, 0, 0], "v": [0, 100, 0], "material": "glass"},
             {"shape": "rectangle", "corner": )" +
           vec(cx - 2, cy + 2 * c, cz - 2 * s) + R"(, "u": [4, 0, 0], "v": )" +
           vec(0, -4 * c, 4 * s) +
           R"(, "material": "lamp"}], "render": {"method": "pt", "seed": 5}})";
}

struct Measured {
    double mean = 0, stdErr = 0;
};

Measured render(const std::string& text, int phases = 24) {
    const scenefile::SceneFile sf = scenefile::parseScene(text, "polar.json", ".", {});
    auto scene = Scene::build(sf.scene);
    RenderSettings rs = sf.render;
    rs.phases = phases;
    rs.samplesPerPhase = 64;
    const Film film = imphoton::render(*scene, rs).film;
    const auto r = test::regionMean(film, [](int, int) { return true; });
    return {r.mean, r.stdErr};
}

// Within the render's own error (4 standard errors) and 1 % of the closed form.
void expectNear(const Measured& m, double expected, const std::string& what) {
    EXPECT_NEAR(m.mean, expected, 4 * m.stdErr + 0.01 * expected) << what;
    EXPECT_LT(m.stdErr, 0.01 * expected + 1e-9) << what << ": too noisy to judge";
}

}  // namespace

TEST(Polarization, PolarizedEmitterSeenInGlassGivesTheSAndPReflectances) {
    const double brewster = std::atan(1.52) / kDeg;
    for (double theta : {0.0, 45.0, brewster, 64.5}) {
        const FresnelSP R = fresnelDielectricSP(std::cos(theta * kDeg), 1.52);
        const Measured s = render(reflectionScene(theta, R"({"axis": [1, 0, 0]})", ""));
        expectNear(s, R.s, "s at " + std::to_string(theta));
        // p: E in the plane of incidence (the axis is projected across the ray).
        const Measured p = render(reflectionScene(theta, R"({"axis": [0, 0, 1]})", ""));
        if (std::abs(theta - brewster) < 1e-9) {
            EXPECT_LT(p.mean, 1e-5 * R.s) << "p at Brewster's angle";
        } else if (theta == 0) {
            // Straight down the axis z lies along the ray: no preferred direction, unpolarized.
            expectNear(p, (R.s + R.p) / 2, "p at 0");
        } else {
            expectNear(p, R.p, "p at " + std::to_string(theta));
        }
    }
}

TEST(Polarization, UnpolarizedEmitterThroughAnAnalyzer) {
    const FresnelSP R = fresnelDielectricSP(std::cos(64.5 * kDeg), 1.52);
    expectNear(render(reflectionScene(64.5, "", R"({"axis": [1, 0, 0]})")), R.s / 2, "s analyzer");
    // Sunglasses: the axis straight up in the eye's frame passes p here.
    expectNear(render(reflectionScene(64.5, "", R"({"axis": [0, 0, 1]})")), R.p / 2, "p analyzer");
    // A scalar scene gives the unpolarized mean.
    expectNear(render(reflectionScene(64.5, "", "")), (R.s + R.p) / 2, "no polarizer");
}

TEST(Polarization, CrossedStatesAreDark) {
    // The s-polarized HUD emitter in the windshield, seen through a p analyzer.
    const Measured crossed =
        render(reflectionScene(64.5, R"({"axis": [1, 0, 0]})", R"({"axis": [0, 0, 1]})"));
    const Measured open =
        render(reflectionScene(64.5, R"({"axis": [1, 0, 0]})", R"({"axis": [1, 0, 0]})"));
    EXPECT_LT(crossed.mean, 0.01 * open.mean);
    EXPECT_GT(open.mean, 0.2);
}

TEST(Polarization, MalusLawBetweenEmitterAndAnalyzer) {
    // The camera looks straight at an emitter polarized along x through an analyzer at phi:
    // cos² phi of the luminance, no randomness in the chain (a 1° field: off the axis the two
    // axes, projected across the ray, are no longer exactly at phi).
    for (double phi : {0.0, 30.0, 60.0, 90.0}) {
        const double c = std::cos(phi * kDeg), s = std::sin(phi * kDeg);
        const std::string text =
            R"({"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0], "up": [0, 0, 1], "fov_deg": 1, "width": 8, "height": 8,
                 "polarizer": {"axis": )" +
            vec(c, 0, s) + R"(}},
               "materials": {"lamp": {"type": "emitter", "luminance": 2, "polarization": {"axis": [1, 0, 0]}}},
               "objects": [{"shape": "rectangle", "corner": [-1, 1, -1], "u": [2, 0, 0], "v": [0, 0, 2], "material": "lamp"}],
               "render": {"method": "pt", "seed": 1}})";
        const Measured m = render(text, 2);
        EXPECT_NEAR(m.mean, 2 * c * c, 1e-5 + 1e-5 * 2 * c * c) << phi;
    }
}

TEST(Polarization, PhotonMethodsRefusePolarizedScenes) {
    const scenefile::SceneFile sf = scenefile::parseScene(
        reflectionScene(45, R"({"axis": [1, 0, 0]})", ""), "polar.json", ".", {});
    auto scene = Scene::build(sf.scene);
    try {
        chooseMethod("cpim", scene->transport());
        FAIL() << "cpim accepted a polarized scene";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "render.method: cpim does not carry polarized light yet (material 'lamp' "
                     "emits polarized light); use pt or auto");
    }
    EXPECT_EQ(chooseMethod("auto", scene->transport()).method->name, std::string("pt"));
}

TEST(Polarization, BadPolarizationInputIsAClearError) {
    auto errorOf = [](const std::string& text) {
        try {
            scenefile::parseScene(text, "polar.json", ".", {});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(errorOf(reflectionScene(45, R"({"axis": [0, 0, 0]})", "")),
              "polar.json: materials.lamp.polarization.axis: must not be zero");
    EXPECT_EQ(errorOf(reflectionScene(45, R"({"axis": [1, 0, 0], "degree": 1.5})", "")),
              "polar.json: materials.lamp.polarization.degree: must be in [0, 1]");
    EXPECT_EQ(errorOf(reflectionScene(45, "",
                                      R"({"axis": [0, 0.7071067811865476, -0.7071067811865476]})")),
              "polar.json: camera.polarizer.axis: lies along the line of sight: a polarizer's "
              "axis must lie across it");
}
