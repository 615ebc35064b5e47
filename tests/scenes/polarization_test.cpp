// Polarized light along specular chains (integrators/polarized_chain.h) rendered with each
// method (pt, pm, cpim), against closed forms: a polarized emitter seen in a glass plane gives
// R_s L and R_p L (0°, 45°, Brewster's angle, the HUD's 64.5°), an unpolarized one seen through
// a camera analyzer R L / 2 for the analyzer's state, Malus's law between a polarized emitter
// and the analyzer and between two polarizer sheets, crossed states dark, a pile of plates;
// and on the light side, sunlight through a polarizer sheet reflected by glass onto a wall
// (the caustic photons carry the state) and through two sheets onto it (next-event
// estimation through windows carries it).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "imphoton/core/error.h"
#include "imphoton/materials/fresnel.h"
#include "imphoton/render/method_registry.h"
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
           R"(, "material": "lamp"}], "render": {"method": "METHOD", "seed": 5}})";
}

struct Measured {
    double mean = 0, stdErr = 0;
};

const char* const kMethods[] = {"pt", "pm", "cpim"};

// Renders `text` with `method` in place of METHOD; the mean over the image, or over its
// central half in each direction when `centre`.
Measured render(std::string text, int phases = 24, const std::string& method = "pt",
                bool centre = false) {
    if (const size_t at = text.find("METHOD"); at != std::string::npos) text.replace(at, 6, method);
    const scenefile::SceneFile sf = scenefile::parseScene(text, "polar.json", ".", {});
    auto scene = Scene::build(sf.scene);
    RenderSettings rs = sf.render;
    rs.phases = phases;
    rs.samplesPerPhase = 64;
    const Film film = imphoton::render(*scene, rs).film;
    const int w = film.width(), h = film.height();
    const auto r = test::regionMean(film, [&](int x, int y) {
        return !centre || (4 * x >= w && 4 * x < 3 * w && 4 * y >= h && 4 * y < 3 * h);
    });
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
    for (const char* method : kMethods)
        for (double theta : {0.0, 45.0, brewster, 64.5}) {
            const std::string at = std::string(method) + " at " + std::to_string(theta);
            const FresnelSP R = fresnelDielectricSP(std::cos(theta * kDeg), 1.52);
            const Measured s =
                render(reflectionScene(theta, R"({"axis": [1, 0, 0]})", ""), 24, method);
            expectNear(s, R.s, "s " + at);
            // p: E in the plane of incidence (the axis is projected across the ray).
            const Measured p =
                render(reflectionScene(theta, R"({"axis": [0, 0, 1]})", ""), 24, method);
            if (std::abs(theta - brewster) < 1e-9) {
                EXPECT_LT(p.mean, 1e-5 * R.s) << "p " << at;
            } else if (theta == 0) {
                // Straight down the axis z lies along the ray: no preferred direction.
                expectNear(p, (R.s + R.p) / 2, "p " + at);
            } else {
                expectNear(p, R.p, "p " + at);
            }
        }
}

TEST(Polarization, CoatingWithSAndPFigures) {
    // A coating given R_s = 0.3, R_p = 0.1 in the glass's place: R_s L and R_p L for s and p
    // lamps, their mean for an unpolarized one; the p figure through a p analyzer, halved.
    auto coated = [](const std::string& lamp, const std::string& analyzer) {
        std::string t = reflectionScene(45, lamp, analyzer);
        const std::string glass = R"("glass": {"type": "dielectric", "ior": 1.52})";
        return t.replace(
            t.find(glass), glass.size(),
            R"("glass": {"type": "coated", "reflectance_s": 0.3, "reflectance_p": 0.1})");
    };
    for (const char* method : kMethods) {
        const std::string m = method;
        expectNear(render(coated(R"({"axis": [1, 0, 0]})", ""), 4, m), 0.3, "s lamp, " + m);
        expectNear(render(coated(R"({"axis": [0, 0, 1]})", ""), 4, m), 0.1, "p lamp, " + m);
        expectNear(render(coated("", ""), 4, m), 0.2, "unpolarized lamp, " + m);
        expectNear(render(coated("", R"({"axis": [0, 0, 1]})"), 4, m), 0.05, "p analyzer, " + m);
    }
}

TEST(Polarization, UnpolarizedEmitterThroughAnAnalyzer) {
    const FresnelSP R = fresnelDielectricSP(std::cos(64.5 * kDeg), 1.52);
    for (const char* method : kMethods) {
        expectNear(render(reflectionScene(64.5, "", R"({"axis": [1, 0, 0]})"), 24, method), R.s / 2,
                   std::string("s analyzer, ") + method);
        // Sunglasses: the axis straight up in the eye's frame passes p here.
        expectNear(render(reflectionScene(64.5, "", R"({"axis": [0, 0, 1]})"), 24, method), R.p / 2,
                   std::string("p analyzer, ") + method);
        // A scalar scene gives the unpolarized mean.
        expectNear(render(reflectionScene(64.5, "", ""), 24, method), (R.s + R.p) / 2,
                   std::string("no polarizer, ") + method);
    }
}

TEST(Polarization, CrossedStatesAreDark) {
    // The s-polarized HUD emitter in the windshield, seen through a p analyzer.
    for (const char* method : kMethods) {
        const Measured crossed = render(
            reflectionScene(64.5, R"({"axis": [1, 0, 0]})", R"({"axis": [0, 0, 1]})"), 24, method);
        const Measured open = render(
            reflectionScene(64.5, R"({"axis": [1, 0, 0]})", R"({"axis": [1, 0, 0]})"), 24, method);
        EXPECT_LT(crossed.mean, 0.01 * open.mean) << method;
        EXPECT_GT(open.mean, 0.2) << method;
    }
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

TEST(Polarization, MalusLawBetweenTwoPolarizerSheets) {
    // An unpolarized lamp behind two sheet polarizers (the first along x, the second at phi),
    // seen straight through them: half the luminance times cos² phi plus the first sheet's
    // leak, (1/1000) sin² phi of the half for its extinction ratio of 1000. For each method.
    for (const char* method : kMethods)
        for (double phi : {0.0, 30.0, 60.0, 90.0}) {
            const double c = std::cos(phi * kDeg), s = std::sin(phi * kDeg);
            const std::string text =
                R"({"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0], "up": [0, 0, 1], "fov_deg": 1, "width": 8, "height": 8},
                   "materials": {"lamp": {"type": "emitter", "luminance": 2},
                                 "p1": {"type": "polarizer", "axis": [1, 0, 0], "extinction_ratio": 1000},
                                 "p2": {"type": "polarizer", "axis": )" +
                vec(c, 0, s) + R"(}},
                   "objects": [{"shape": "rectangle", "corner": [-1, 0.5, -1], "u": [2, 0, 0], "v": [0, 0, 2], "material": "p1"},
                               {"shape": "rectangle", "corner": [-1, 0.7, -1], "u": [2, 0, 0], "v": [0, 0, 2], "material": "p2"},
                               {"shape": "rectangle", "corner": [-1, 1, -1], "u": [2, 0, 0], "v": [0, 0, 2], "material": "lamp"}],
                   "render": {"method": "METHOD", "seed": 1}})";
            const Measured m = render(text, 2, method);
            const double expected = 2 * 0.5 * (c * c + 1e-3 * s * s);
            EXPECT_NEAR(m.mean, expected, 1e-5 + 0.01 * expected) << method << " at " << phi;
        }
}

namespace {

// Sunlight (illuminance 100 klx) through a polarizer sheet (its axis `axis`) reflected by a
// glass plane z = 0 at incidence theta (< 45°, so that the sun does not light the wall's
// front) onto a white wall (reflectance 0.5) square to the reflected beam, 1 m away; the
// camera looks at the wall from 0.5 m. s is x. The scene is small, so that many of the
// sun's photons (emitted over the scene's bounding disc) reach the wall, and the photon
// radii are wide: the wall's irradiance is uniform.
std::string sunThroughPolarizerScene(double thetaDeg, const std::string& axis) {
    const double s = std::sin(thetaDeg * kDeg), c = std::cos(thetaDeg * kDeg);
    // Light travels along (0, s, -c); reflected along r = (0, s, c); the wall at r.
    const Vec3d r{0, s, c}, wall = r, eye = r * 0.5;
    const Vec3d sheet = Vec3d{0, -s, c} * 0.5;  // across the incoming beam, upstream
    // Sheet axes (0, c, s) and x (across the beam, its normal along it); wall axes x and
    // (0, -c, s).
    return R"({"camera": {"position": )" + vec(eye.x, eye.y, eye.z) + R"(, "look_at": )" +
           vec(wall.x, wall.y, wall.z) +
           R"(, "up": [0, 0, 1], "fov_deg": 20, "width": 16, "height": 16},
        "materials": {"glass": {"type": "dielectric", "ior": 1.52},
                      "sheet": {"type": "polarizer", "axis": )" +
           axis + R"(},
                      "wall": {"type": "diffuse", "reflectance": 0.5}},
        "lights": [{"type": "sun", "direction": )" +
           vec(0, -s, c) + R"(, "illuminance": 100000, "angular_diameter_deg": 0.1}],
        "objects": [{"shape": "rectangle", "corner": [-0.5, -0.5, 0], "u": [1, 0, 0], "v": [0, 1, 0], "material": "glass"},
                    {"shape": "rectangle", "corner": )" +
           vec(-0.6, sheet.y - 0.6 * c, sheet.z - 0.6 * s) + R"(, "u": )" +
           vec(0, 1.2 * c, 1.2 * s) + R"(, "v": [1.2, 0, 0], "material": "sheet"},
                    {"shape": "rectangle", "corner": )" +
           vec(-0.3, wall.y + 0.3 * c, wall.z - 0.3 * s) + R"(, "u": [0.6, 0, 0], "v": )" +
           vec(0, -0.6 * c, 0.6 * s) +
           R"(, "material": "wall"}],
        "render": {"method": "METHOD", "seed": 7, "light_paths_per_phase": 1000000,
                   "radius_factor": 4, "caustic_radius_factor": 4}})";
}

}  // namespace

TEST(Polarization, CausticPhotonsCarryThePolarization) {
    // The wall's luminance: 0.5 / pi x 100 klx x 1/2 (the sheet) x R_s or R_p of the glass —
    // light the photon methods bring as caustic photons. pt is left out: its paths would have
    // to hit the small sun through the glass by chance.
    const double theta = 30;
    const FresnelSP R = fresnelDielectricSP(std::cos(theta * kDeg), 1.52);
    const double k = 0.5 / kPi * 1e5 * 0.5;
    for (const char* method : {"pm", "cpim"}) {
        expectNear(render(sunThroughPolarizerScene(theta, "[1, 0, 0]"), 12, method, true), k * R.s,
                   std::string("s sheet, ") + method);
        expectNear(render(sunThroughPolarizerScene(theta, "[0, 0, 1]"), 12, method, true), k * R.p,
                   std::string("p sheet, ") + method);
    }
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
    // A material in the reflection scene's place of the glass.
    auto withGlass = [](const std::string& material) {
        std::string t = reflectionScene(45, "", "");
        const std::string glass = R"("glass": {"type": "dielectric", "ior": 1.52})";
        return t.replace(t.find(glass), glass.size(), R"("glass": )" + material);
    };
    EXPECT_EQ(errorOf(withGlass(R"({"type": "polarizer", "axis": [0, 0, 0]})")),
              "polar.json: materials.glass.axis: must not be zero");
    EXPECT_EQ(errorOf(withGlass(R"({"type": "polarizer", "axis": [1, 0, 0], "transmittance": 0})")),
              "polar.json: materials.glass.transmittance: must be in (0, 1]");
    EXPECT_EQ(
        errorOf(withGlass(R"({"type": "polarizer", "axis": [1, 0, 0], "extinction_ratio": 0.5})")),
        "polar.json: materials.glass.extinction_ratio: must be >= 1");
    EXPECT_EQ(
        errorOf(withGlass(
            R"({"type": "coated", "reflectance": 0.2, "reflectance_s": 0.3, "reflectance_p": 0.1})")),
        "polar.json: materials.glass.reflectance: not allowed with reflectance_s/_p (the "
        "unpolarized figures are their means)");
    EXPECT_EQ(
        errorOf(withGlass(R"({"type": "coated", "reflectance_s": 0.6, "transmittance_s": 0.5})")),
        "polar.json: materials.glass: reflectance_s + transmittance_s must not exceed 1");
    EXPECT_EQ(errorOf(withGlass(R"({"type": "coated", "reflectance_s": 1.2})")),
              "polar.json: materials.glass.reflectance_s: must be in [0, 1]");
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
               "render": {"method": "METHOD", "seed": 9}})";
    };
    const double ts = (1 - Rs) / (1 + (2 * m - 1) * Rs);
    for (const char* method : kMethods) {
        const Measured ls = render(scene("[1, 0, 0]"), 24, method);
        const Measured lp = render(scene("[0, 0, 1]"), 24, method);
        expectNear(ls, 0.5 * ts, std::string("s through the pile, ") + method);
        expectNear(lp, 0.5, std::string("p through the pile, ") + method);
        const double degree = (lp.mean - ls.mean) / (lp.mean + ls.mean);
        EXPECT_NEAR(degree, (1 - ts) / (1 + ts), 0.01) << "degree of polarization, " << method;
    }
}

TEST(Polarization, PathTracerAndPhotonsAgreeOnAPolarizedCaustic) {
    // A lamp polarized along x or z, upstream of the glass in sunThroughPolarizerScene's place
    // of the sheet, lights the wall through the glass: pt finds the lamp from the wall (a
    // camera path's delta chain after a diffuse vertex), pm and cpim bring caustic photons.
    // The two states differ by far more than the error, so agreement is not by chance.
    auto scene = [](const std::string& axis) {
        std::string t = sunThroughPolarizerScene(30, "[1, 0, 0]");
        const size_t l = t.find(R"("lights")"), o = t.find(R"("objects")");
        t.erase(l, o - l);  // no sun
        const std::string sheet = R"("sheet": {"type": "polarizer", "axis": [1, 0, 0]})";
        t.replace(t.find(sheet), sheet.size(),
                  R"("sheet": {"type": "emitter", "luminance": 1000, "polarization": {"axis": )" +
                      axis + "}}");
        return t;
    };
    double last = 0;
    for (const std::string axis : {"[1, 0, 0]", "[0, 0, 1]"}) {
        const Measured pt = render(scene(axis), 12, "pt", true);
        for (const char* method : {"pm", "cpim"}) {
            const Measured m = render(scene(axis), 12, method, true);
            EXPECT_NEAR(m.mean, pt.mean, 4 * std::hypot(m.stdErr, pt.stdErr) + 0.01 * pt.mean)
                << method << ", lamp along " << axis;
        }
        // The lamp also lights the wall directly, the same for both states.
        if (last > 0) {
            EXPECT_GT(last - pt.mean, 6 * pt.stdErr) << "s is reflected more than p";
        }
        last = pt.mean;
    }
}

TEST(Polarization, RenderPolarizationOnLetsGlassAlonePolarize) {
    // Four plates at Brewster's angle in front of an unpolarized lamp, no analyzer: the scalar
    // code takes each face with the unpolarized reflectance R = R_s / 2 and passes
    // (1 - R) / (1 + 7 R); with render.polarization "on" the p half passes whole and the s half
    // by Stokes' formula, (1 + T_s) / 2.
    const double n = 1.52, brewster = std::atan(n), c = std::cos(brewster), s = std::sin(brewster);
    const double Rs = fresnelDielectricSP(c, n).s, R = Rs / 2;
    std::string objects;
    for (int k = 0; k < 4; ++k)
        for (int face = 0; face < 2; ++face) {
            const double yy = 1 + 0.05 * k + face * 0.01 * c, zz = face * 0.01 * s;
            const std::string u = face == 0 ? "[8, 0, 0]" : vec(0, -8 * s, 8 * c);
            const std::string v = face == 0 ? vec(0, -8 * s, 8 * c) : "[8, 0, 0]";
            objects += R"({"shape": "rectangle", "corner": )" + vec(-4, yy + 4 * s, zz - 4 * c) +
                       R"(, "u": )" + u + R"(, "v": )" + v + R"(, "material": "glass"}, )";
        }
    auto scene = [&](const std::string& polarization) {
        return R"({"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0], "up": [0, 0, 1], "fov_deg": 0.5, "width": 8, "height": 8},
                   "materials": {"glass": {"type": "dielectric", "ior": 1.52}, "lamp": {"type": "emitter", "luminance": 1}},
                   "objects": [)" +
               objects +
               R"({"shape": "rectangle", "corner": [-3, 8, -3], "u": [6, 0, 0], "v": [0, 0, 6], "material": "lamp"}],
                   "render": {"method": "pt", "seed": 9, "polarization": ")" +
               polarization + R"("}})";
    };
    expectNear(render(scene("auto")), (1 - R) / (1 + 7 * R), "scalar");
    // The render says whether it carried polarization, and why.
    for (const std::string mode : {"auto", "on"}) {
        const scenefile::SceneFile sf = scenefile::parseScene(scene(mode), "polar.json", ".", {});
        RenderSettings rs = sf.render;
        rs.phases = 1;
        EXPECT_EQ(imphoton::render(*Scene::build(sf.scene), rs).polarization,
                  mode == "on" ? "render.polarization is on" : "");
    }
    const double ts = (1 - Rs) / (1 + 7 * Rs);
    expectNear(render(scene("on")), (1 + ts) / 2, "polarized");
    try {
        scenefile::parseScene(scene("yes"), "polar.json", ".", {});
        FAIL() << "render.polarization \"yes\" was accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "polar.json: render.polarization: must be \"auto\" or \"on\", got 'yes'");
    }
}
