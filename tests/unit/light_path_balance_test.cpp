// cpim's balance of light paths against camera samples: the variance components it reads off
// the quarter images, and the optimum it steers to.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "imphoton/render/light_path_balance.h"

using namespace imphoton;

namespace {

constexpr int kW = 200, kH = 200;
constexpr double kMu = 50;  // cd/m², every pixel

Film filmOfMean() {
    Film f(kW, kH, {});
    PhaseImage p{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}, {}};
    f.addPhase(p);
    return f;
}

// Quarters Q_cl = mu (1 + alpha_c + beta_l + gamma_cl) with independent normal effects of
// standard deviations sa, sb, sg (relative): the two-factor model the balance assumes. Then
// E[C²] = mu² (2 sa² + sg²), E[L²] = mu² (2 sb² + sg²), E[I²] = mu² sg².
PhaseImage quarters(double sa, double sb, double sg, uint32_t seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> n01;
    PhaseImage img{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}, {}};
    img.quarters.resize(4 * img.pixels.size());
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        const double a[2] = {sa * n01(gen), sa * n01(gen)}, b[2] = {sb * n01(gen), sb * n01(gen)};
        for (int c = 0; c < 2; ++c)
            for (int l = 0; l < 2; ++l)
                img.quarters[4 * i + 2 * c + l] =
                    static_cast<float>(kMu * (1 + a[c] + b[l] + sg * n01(gen)));
    }
    return img;
}

PhaseStats costs(uint64_t lightPaths, double cameraCost, double lightCost,
                 uint64_t lightEvents = 1000000) {
    PhaseStats st;
    st.lightPaths = lightPaths;
    st.cameraCost = cameraCost;
    st.lightCost = lightCost;
    st.lightEvents = lightEvents;
    return st;
}

}  // namespace

TEST(LightPathBalance, ReadsTheVarianceComponentsOffTheQuarters) {
    const uint64_t nE = 1000, nL = 1000;
    const double sa = 0.02, sb = 0.01, sg = 0.015;
    const Film film = filmOfMean();
    LightPathBalance b(nE);
    b.update(quarters(sa, sb, sg, 1), costs(nL, 1000, 1000), film);
    // A N_E = N_E sa² / 2 (camera main effect); B = N_L (2 sb² + sg²) / 4 (light paths and
    // the interaction, which more light paths also reduce). 40 000 pixels: about 1 %.
    EXPECT_NEAR(b.cameraVariance(), nE * sa * sa / 2, 0.03 * nE * sa * sa / 2);
    const double bTrue = nL * (2 * sb * sb + sg * sg) / 4;
    EXPECT_NEAR(b.lightVariance(), bTrue, 0.03 * bTrue);
    // N_L* = sqrt(B T_E / (A t_L)) with T_E = 1000, t_L = 1 per path.
    const double optimum = std::sqrt(bTrue * 1000 / ((sa * sa / 2) * 1.0));
    EXPECT_NEAR(b.optimalRatio() * nE, optimum, 0.03 * optimum);
    // A million contributions: B is known to 0.3 %, so the step goes to within 0.15 % of it.
    EXPECT_NEAR(static_cast<double>(b.next()), b.optimalRatio() * nE, 0.002 * optimum + 1);
}

TEST(LightPathBalance, CheapLightPathsAndANoisyLightSideAskForMore) {
    const uint64_t nE = 1000;
    const Film film = filmOfMean();
    // Light side noisy, light paths cheap: the optimum is far above N_E; one phase moves N_L
    // by at most 2x, and never past 16 N_E.
    LightPathBalance up(nE);
    uint64_t nL = nE;
    for (int k = 0; k < 10; ++k) {
        up.update(quarters(0.001, 0.05, 0.0, 10 + k), costs(nL, 1e6, 1e-3 * nL), film);
        EXPECT_LE(up.next(), 2 * nL);
        nL = up.next();
    }
    EXPECT_EQ(nL, 16 * nE);
    // Light side silent: as few light paths as allowed (N_E / 64), halving per phase.
    LightPathBalance down(nE);
    nL = nE;
    for (int k = 0; k < 8; ++k) {
        down.update(quarters(0.02, 0.0, 0.0, 30 + k), costs(nL, 1000, nL), film);
        EXPECT_GE(down.next(), nL / 2);
        nL = down.next();
    }
    EXPECT_EQ(nL, (nE + 32) / 64);
}

TEST(LightPathBalance, ALightSideOfFewContributionsMovesOnlyAsFarAsItsUncertaintyAllows) {
    // A light side of rare events is mostly silent with rare huge values: B is trusted within
    // B (1 +- 3 / sqrt(n)) for n contributions pooled over the window.
    const Film film = filmOfMean();
    // Read as very noisy from four contributions: the lower bound is 0, N_L stays ...
    LightPathBalance noisy(1000);
    noisy.update(quarters(0.001, 0.05, 0.0, 51), costs(1000, 1e6, 1, 4), film);
    EXPECT_EQ(noisy.next(), 1000u);
    EXPECT_GT(noisy.optimalRatio(), 2.0);  // although the point estimate asks for more
    // ... and from a million it doubles.
    LightPathBalance sure(1000);
    sure.update(quarters(0.001, 0.05, 0.0, 51), costs(1000, 1e6, 1, 1000000), film);
    EXPECT_EQ(sure.next(), 2000u);
    // Silent from a few contributions: nothing to lose, down by the step limit.
    LightPathBalance silent(1000);
    silent.update(quarters(0.02, 0.0, 0.0, 50), costs(1000, 1000, 1000, 4), film);
    EXPECT_EQ(silent.next(), 500u);
    // None at all: nothing is known, N_L stays.
    LightPathBalance none(1000);
    none.update(quarters(0.02, 0.0, 0.0, 52), costs(1000, 1000, 1000, 0), film);
    EXPECT_EQ(none.next(), 1000u);
    // An optimum 10 % below N_L: 100 contributions (B within +-30 %, N_L* within about
    // +14 %) cannot tell it from N_L; 10 000 can (+-3 %).
    const double sa = 0.02, sb = 0.018;
    const double opt = std::sqrt(1000 * (2 * sb * sb) / 4 * 1000 / (sa * sa / 2 * 1.0));
    ASSERT_GT(opt, 800);
    ASSERT_LT(opt, 950);
    LightPathBalance few(1000), many(1000);
    few.update(quarters(sa, sb, 0.0, 53), costs(1000, 1000, 1000, 100), film);
    many.update(quarters(sa, sb, 0.0, 53), costs(1000, 1000, 1000, 10000), film);
    EXPECT_EQ(few.next(), 1000u);
    EXPECT_LT(many.next(), 1000u);
    EXPECT_NEAR(static_cast<double>(many.next()), opt, 0.05 * opt);
}

TEST(LightPathBalance, PhasesWithoutQuartersLeaveItAlone) {
    const Film film = filmOfMean();
    LightPathBalance b(4096);
    PhaseImage plain{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}, {}};
    b.update(plain, costs(4096, 1, 1), film);
    EXPECT_EQ(b.next(), 4096u);
    EXPECT_EQ(b.cameraVariance(), 0.0);
}
