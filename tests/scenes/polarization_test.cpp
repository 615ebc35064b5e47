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

TEST(Polarization, PileOfPlatesPolarizesByStokesFormula) {
    // m glass plates at Brewster's angle between an unpolarized emitter and the camera: p light
    // passes every surface whole, s light keeps (1 - R) / (1 + (2m - 1) R) of itself with the
    // reflections between the surfaces summed incoherently (Stokes' pile-of-plates formula;
    // the path tracer follows those reflections too). Seen through an s and a p analyzer.
    const double n = 1.52, brewster = std::atan(n);
    const double Rs = fresnelDielectricSP(std::cos(brewster), n).s;
    const int m = 4;
    // The camera looks along +y; plate normals tilted by Brewster's angle in the YZ plane; the
    // lamp (6 m square, 8 m away) is seen only through the plates, not in their reflections.
    const double c = std::cos(brewster), s = std::sin(brewster);
    auto scene = [&](const std::string& axis) {
        std::string objects;
        for (int k = 0; k < m; ++k) {
            const double y = 1 + 0.05 * k;  // close: reflections between plates stay in view
            // Front face: outward normal (0, -c, -s) towards the camera; back face 1 cm behind.
            for (int face = 0; face < 2; ++face) {
                const double yy = y + face * 0.01 * c, zz = face * 0.01 * s;
                // u = x, v = (0, -s, c) (in the plate); u × v = (0, -c, -s) for the front face.
                const std::string u = face == 0 ? "[8, 0, 0]" : vec(0, -8 * s, 8 * c);
                const std::string v = face == 0 ? vec(0, -8 * s, 8 * c) : "[8, 0, 0]";
                objects += R"({"shape": "rectangle", "corner": )" +
                           vec(-4, yy + 4 * s, zz - 4 * c) + R"(, "u": )" + u + R"(, "v": )" + v +
                           R"(, "material": "glass"}, )";
            }
        }
        return R"({"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0], "up": [0, 0, 1], "fov_deg": 0.5, "width": 8, "height": 8, "polarizer": {"axis": )" +
               axis +
               R"(}}, "materials": {"glass": {"type": "dielectric", "ior": 1.52}, "lamp": {"type": "emitter", "luminance": 1}},
               "objects": [)" +
               objects +
               R"({"shape": "rectangle", "corner": [-3, 8, -3], "u": [6, 0, 0], "v": [0, 0, 6], "material": "lamp"}],
               "render": {"method": "pt", "seed": 9}})";
    };
    const Measured ls = render(scene("[1, 0, 0]"));
    const Measured lp = render(scene("[0, 0, 1]"));
    const double ts = (1 - Rs) / (1 + (2 * m - 1) * Rs);
    expectNear(ls, 0.5 * ts, "s through the pile");
    expectNear(lp, 0.5, "p through the pile");
    const double degree = (lp.mean - ls.mean) / (lp.mean + ls.mean);
    EXPECT_NEAR(degree, (1 - ts) / (1 + ts), 0.01) << "degree of polarization";
}
