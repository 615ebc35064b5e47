// Stokes vectors and Mueller matrices (polarization/) against closed forms: Fresnel's s and p
// reflectances and Brewster's angle, energy conservation at an interface, Malus's law, the
// mirror's reversal of handedness, the Fresnel rhomb (two total internal reflections make
// linear light circular), basis rotations, and the pile of plates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imphoton/materials/fresnel.h"
#include "imphoton/polarization/mueller.h"

using namespace imphoton;
using namespace imphoton::polarization;

namespace {

constexpr double kPiD = std::numbers::pi;
constexpr double kDeg = kPiD / 180;

}  // namespace

TEST(Polarization, FresnelReflectionGivesTheSAndPReflectances) {
    for (double deg : {0.0, 30.0, 45.0, 64.5, 80.0}) {
        const double c = std::cos(deg * kDeg);
        const FresnelSP R = fresnelDielectricSP(c, 1.52);
        const Mueller m = fresnelReflection(c, 1.52);
        // s light is polarized along x (S1 = +1), p light along y (S1 = -1).
        EXPECT_NEAR((m * Stokes::linear(1, 0))[0], R.s, 1e-12) << deg;
        EXPECT_NEAR((m * Stokes::linear(1, kPiD / 2))[0], R.p, 1e-12) << deg;
        // Unpolarized light: the renderer's scalar Fresnel.
        EXPECT_NEAR((m * Stokes::unpolarized(1))[0], fresnelDielectric(float(c), 1.52f), 1e-6);
        // Reflection and transmission share the intensity, for any state.
        const Mueller t = fresnelTransmission(c, 1.52);
        for (double a : {0.0, 0.3, 1.0})
            EXPECT_NEAR((m * Stokes::linear(1, a))[0] + (t * Stokes::linear(1, a))[0], 1, 1e-12);
    }
    // 64.5° on n = 1.52, the HUD's windshield: 23.0 % of s light, 1.1 % of p light.
    const Mueller hud = fresnelReflection(std::cos(64.5 * kDeg), 1.52);
    EXPECT_NEAR((hud * Stokes::linear(1, 0))[0], 0.2297, 5e-4);
    EXPECT_NEAR((hud * Stokes::linear(1, kPiD / 2))[0], 0.0106, 5e-4);
}

TEST(Polarization, BrewsterReflectionIsPurelyS) {
    const double brewster = std::atan(1.52);
    const Mueller m = fresnelReflection(std::cos(brewster), 1.52);
    EXPECT_NEAR((m * Stokes::linear(1, kPiD / 2))[0], 0, 1e-15);
    const Stokes r = m * Stokes::unpolarized(1);
    EXPECT_NEAR(r.degree(), 1, 1e-12);
    EXPECT_GT(r[1], 0);  // along s
}

TEST(Polarization, MalusLawThroughTwoPolarizers) {
    for (double phi : {0.0, 20.0, 45.0, 70.0, 90.0}) {
        const Mueller pair = linearPolarizer(phi * kDeg) * linearPolarizer(0);
        const double passed = (pair * Stokes::unpolarized(1))[0];
        const double c = std::cos(phi * kDeg);
        EXPECT_NEAR(passed, 0.5 * c * c, 1e-12) << phi;
    }
    // A sheet with an extinction ratio of 1000 leaks 1/1000 across its axis.
    const Mueller sheet = linearPolarizer(0, 0.9, 1000);
    EXPECT_NEAR((sheet * Stokes::linear(1, kPiD / 2))[0], 0.9e-3, 1e-15);
    EXPECT_NEAR((sheet * Stokes::linear(1, 0))[0], 0.9, 1e-15);
}

TEST(Polarization, MirrorsReverseHandednessAndKeepLinearStates) {
    const Stokes circular{{1, 0, 0, 1}};
    EXPECT_NEAR((idealMirror() * circular)[3], -1, 1e-15);
    EXPECT_NEAR((idealMirror() * Stokes::linear(1, 0))[1], 1, 1e-15);
    // Glass at normal incidence does the same at 4.26 % (r_s = -r_p).
    const Stokes glass = fresnelReflection(1, 1.52) * circular;
    EXPECT_NEAR(glass[0], 0.0426, 5e-5);
    EXPECT_NEAR(glass[3], -glass[0], 1e-15);
}

TEST(Polarization, FresnelRhombMakesLinearLightCircular) {
    // Inside glass of n = 1.51, total internal reflection at 54.6° retards p against s by 45°;
    // two of them, light polarized at 45° to the plane of incidence leaves circular.
    const double c = std::cos(54.6 * kDeg);
    const Mueller tir = fresnelReflection(c, 1 / 1.51);
    const Stokes out = tir * (tir * Stokes::linear(1, kPiD / 4));
    EXPECT_NEAR(out[0], 1, 1e-12);  // total: nothing lost
    EXPECT_GT(std::abs(out[3]), 0.999);
    EXPECT_NEAR(out.degree(), 1, 1e-12);
    // Nothing is transmitted beyond the critical angle.
    EXPECT_EQ(fresnelTransmission(c, 1 / 1.51)(0, 0), 0);
}

TEST(Polarization, BasisRotationsAndRotatedElements) {
    const Stokes v = Stokes::linear(2, 0.3);
    const Stokes half = rotateBasis(v, kPiD);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(half[i], v[i], 1e-12);  // a half turn: the same
    const Stokes quarter = rotateBasis(v, kPiD / 2);
    EXPECT_NEAR(quarter[1], -v[1], 1e-12);
    EXPECT_NEAR(quarter[2], -v[2], 1e-12);
    // Light polarized at 0.3 rad, described in a basis turned by 0.3 rad, lies along x.
    const Stokes along = rotateBasis(v, 0.3);
    EXPECT_NEAR(along[1], 2, 1e-12);
    // basisAngle: x to y about z is a quarter turn.
    EXPECT_NEAR(basisAngle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPiD / 2, 1e-15);
    // A polarizer turned by 0.3 rad passes that light whole.
    EXPECT_NEAR((linearPolarizer(0.3) * v)[0], 2, 1e-12);
    EXPECT_NEAR((rotated(linearPolarizer(0), 0.3) * v)[0], 2, 1e-12);
}

TEST(Polarization, PileOfPlatesAtBrewsterPolarizesByItsClosedForm) {
    // m plates at Brewster's angle, multiple reflections neglected: p passes whole, s keeps
    // (1 - R_s)^(2m), so unpolarized light leaves with degree (1 - T_s) / (1 + T_s).
    const double n = 1.52, brewster = std::atan(n);
    const double cosInside = std::cos(std::asin(std::sin(brewster) / n));  // also Brewster inside
    const double Rs = fresnelDielectricSP(std::cos(brewster), n).s;
    for (int m : {1, 4, 10}) {
        Stokes v = Stokes::unpolarized(1);
        for (int k = 0; k < m; ++k)
            v = fresnelTransmission(cosInside, 1 / n) *
                (fresnelTransmission(std::cos(brewster), n) * v);
        const double Ts = std::pow(1 - Rs, 2 * m);
        EXPECT_NEAR(v.degree(), (1 - Ts) / (1 + Ts), 1e-12) << m;
        EXPECT_NEAR(v[0], 0.5 * (1 + Ts), 1e-12) << m;
    }
}

TEST(Polarization, DepolarizerKeepsOnlyTheIntensity) {
    const Stokes v = depolarizer(0.5) * Stokes::linear(1, 0.2);
    EXPECT_NEAR(v[0], 0.5, 1e-15);
    EXPECT_EQ(v.degree(), 0);
}
