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
    PhaseImage p{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}};
    f.addPhase(p);
    return f;
}

// Quarters Q_cl = mu (1 + alpha_c + beta_l + gamma_cl) with independent normal effects of
// standard deviations sa, sb, sg (relative): the two-factor model the balance assumes. Then
// E[C²] = mu² (2 sa² + sg²), E[L²] = mu² (2 sb² + sg²), E[I²] = mu² sg².
PhaseImage quarters(double sa, double sb, double sg, uint32_t seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> n01;
    PhaseImage img{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}};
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
    EXPECT_EQ(b.next(), static_cast<uint64_t>(std::llround(b.optimalRatio() * nE)));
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

TEST(LightPathBalance, AFewLightEventsLeaveTheLightPathsAlone) {
    // A light side that found only a handful of contributions may be rare-event dominated:
    // whether it reads as silent or as very noisy, N_L stays.
    const Film film = filmOfMean();
    LightPathBalance b(1000);
    b.update(quarters(0.02, 0.0, 0.0, 50), costs(1000, 1000, 1000, 999), film);
    EXPECT_EQ(b.next(), 1000u);
    b.update(quarters(0.001, 0.05, 0.0, 51), costs(1000, 1e6, 1, 999), film);
    EXPECT_EQ(b.next(), 1000u);
    // With enough of them it moves (here: the light side silent, down by the step limit).
    LightPathBalance c(1000);
    c.update(quarters(0.02, 0.0, 0.0, 52), costs(1000, 1000, 1000, 1000), film);
    EXPECT_EQ(c.next(), 500u);
}

TEST(LightPathBalance, PhasesWithoutQuartersLeaveItAlone) {
    const Film film = filmOfMean();
    LightPathBalance b(4096);
    PhaseImage plain{kW, kH, std::vector<Rgb>(static_cast<size_t>(kW) * kH, Rgb(kMu)), {}};
    b.update(plain, costs(4096, 1, 1), film);
    EXPECT_EQ(b.next(), 4096u);
    EXPECT_EQ(b.cameraVariance(), 0.0);
}
