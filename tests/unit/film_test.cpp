// The film's per-pixel statistics over phases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "imphoton/core/student_t.h"
#include "imphoton/render/film.h"

using namespace imphoton;

namespace {
PhaseImage constant(int w, int h, float v) {
    PhaseImage p{w, h, std::vector<Rgb>(static_cast<size_t>(w) * h, Rgb(v)), {}, {}};
    return p;
}
}  // namespace

TEST(Film, StandardErrorOfTheMeanOverPhases) {
    Film f(2, 1, {});
    const float values[] = {1, 2, 3, 4, 6};
    for (float v : values) {
        PhaseImage p = constant(2, 1, 5.f);
        p.pixels[0] = Rgb(v);
        f.addPhase(p);
    }
    // Sample mean 3.2, sample variance 3.7, SE = sqrt(3.7/5), widened for 5 phases by
    // Student's t (t_4(97.7 %) / 2 = 1.43465, by numerical integration of the density) and combined
    // with the float floor.
    EXPECT_NEAR(f.meanY(0), 3.2, 1e-6);
    EXPECT_NEAR(f.stdErrY(0), std::hypot(std::sqrt(3.7 / 5) * 1.43465, 3.2 * kFloatResolution),
                1e-4);
    EXPECT_NEAR(f.stdErrY(0) / errorBarFactor(5), std::sqrt(3.7 / 5), 1e-6);
    // No scatter at all: the float floor.
    EXPECT_DOUBLE_EQ(f.stdErrY(1), 5 * kFloatResolution);
    EXPECT_NEAR(f.mean(0).luminance(), 3.2f, 1e-5f);
}

TEST(Film, ErrorIsUndefinedBeforeTwoPhasesAndIgnoresDarkAndMaskedPixels) {
    Film f(3, 1, {1, 1, 0});
    PhaseImage a = constant(3, 1, 0.f), b = constant(3, 1, 0.f);
    a.pixels[0] = Rgb(1.f), b.pixels[0] = Rgb(3.f);
    a.pixels[2] = Rgb(100.f), b.pixels[2] = Rgb(0.f);  // masked: outside a fisheye circle
    f.addPhase(a);
    EXPECT_TRUE(std::isinf(f.relativeError()));
    f.addPhase(b);
    // Only pixel 0 carries light: mean 2, SE 1, relative error 0.5 — times 6.98 for two
    // phases (Student's t with one degree of freedom).
    EXPECT_NEAR(f.relativeError(), 0.5 * errorBarFactor(2), 1e-6);
    EXPECT_NEAR(f.fractionAbove(3.4), 1.0, 1e-12);
    EXPECT_NEAR(f.fractionAbove(3.6), 0.0, 1e-12);
}

TEST(Film, MergingTwoFilmsGivesTheFilmOfAllTheirPhases) {
    // Phases {1, 2} and {3, 4, 6}: the merged film is the film of {1, 2, 3, 4, 6}.
    Film a(1, 1, {}), b(1, 1, {});
    for (float v : {1.f, 2.f}) a.addPhase(constant(1, 1, v));
    for (float v : {3.f, 4.f, 6.f}) b.addPhase(constant(1, 1, v));
    a.merge(b);
    EXPECT_EQ(a.phases(), 5);
    EXPECT_NEAR(a.meanY(0), 3.2, 1e-12);
    EXPECT_NEAR(a.stdErrY(0), meanErrorBar(3.7, 5, 3.2), 1e-12);
    EXPECT_NEAR(a.mean(0).r, 3.2f, 1e-6f);
    // Merging an empty film changes nothing; so does a round trip through the accumulators.
    a.merge(Film(1, 1, {}));
    const Film c =
        Film::fromAccumulators(1, 1, a.viewMask(), a.phases(), a.sumRgb(), a.meanYs(), a.m2Ys());
    EXPECT_EQ(c.phases(), 5);
    EXPECT_EQ(c.stdErrY(0), a.stdErrY(0));
}

TEST(Film, RefusesToMergeFilmsOfDifferentSizes) {
    Film a(2, 1, {}), b(1, 2, {});
    try {
        a.merge(b);
        FAIL() << "no error";
    } catch (const std::exception& e) {
        EXPECT_STREQ(e.what(), "film merge: images differ in size or view (2 x 1 and 1 x 2)");
    }
    EXPECT_THROW(Film::fromAccumulators(2, 1, {1, 1}, 1, {0, 0, 0}, {0, 0}, {0, 0}),
                 std::exception);
}

namespace {
// Phases of a 16 x 16 image of luminance 1 whose bias estimates are `bias` plus Gaussian noise
// of `sd`, drawn per pixel, or once per 4 x 4 block (noise shared by neighbours, as pixels
// that gather the same photons share it).
Film biasedFilm(int phases, double bias, double sd, bool perBlock, uint32_t seed) {
    constexpr int kN = 16;
    Film f(kN, kN, {});
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sd);
    for (int p = 0; p < phases; ++p) {
        PhaseImage img = constant(kN, kN, 1.f);
        img.bias.assign(kN * kN, 0.f);
        double shared[kN / 4][kN / 4];
        for (auto& row : shared)
            for (double& v : row) v = noise(rng);
        for (int y = 0; y < kN; ++y)
            for (int x = 0; x < kN; ++x)
                img.bias[y * kN + x] =
                    static_cast<float>(bias + (perBlock ? shared[y / 4][x / 4] : noise(rng)));
        f.addPhase(img);
    }
    return f;
}
}  // namespace

TEST(Film, BiasFigureIsTheBlocksRmsBiasWithTheirNoiseTakenOut) {
    // 64 phases, a 5 % bias under noise of 20 % a pixel and phase: a block's mean bias has a
    // standard error of 20 % / sqrt(16 x 64) = 0.6 %, and over the 16 blocks the figure's own
    // scatter is about 3 % of it. Without the noise taken out it would read 5.04 %.
    const Film f = biasedFilm(64, 0.05, 0.2, false, 1);
    ASSERT_TRUE(f.hasBias());
    EXPECT_NEAR(f.relativeBias(), 0.05, 0.006);
    EXPECT_NEAR(f.totalRelativeError(), std::hypot(f.relativeError(), f.relativeBias()), 1e-15);
    // Noise shared by a block's pixels is 4x the standard error of the block mean (16 pixels
    // no longer average it down): the phases' spread of the block sums still takes it out
    // (a per-pixel variance sum would leave sqrt(0.05² + 0.2² / 64 x 15 / 16) = 5.9 %).
    EXPECT_NEAR(biasedFilm(64, 0.05, 0.2, true, 2).relativeBias(), 0.05, 0.012);
    // No bias: the figure is what the noise leaves, far below the 2.5 % a block's standard
    // error is, and exactly 0 without any scatter.
    EXPECT_LT(biasedFilm(64, 0.0, 0.2, true, 3).relativeBias(), 0.012);
    EXPECT_EQ(biasedFilm(8, 0.0, 0.0, false, 4).relativeBias(), 0.0);
    EXPECT_TRUE(std::isinf(biasedFilm(1, 0.05, 0.0, false, 5).relativeBias()));
    // Negative bias counts as much as positive.
    EXPECT_NEAR(biasedFilm(8, -0.05, 0.0, false, 6).relativeBias(), 0.05, 1e-6);
}

TEST(Film, PhasesWithoutABiasEstimateCountAsUnbiased) {
    Film f(2, 2, {});
    f.addPhase(constant(2, 2, 1.f));
    EXPECT_FALSE(f.hasBias());
    EXPECT_EQ(f.meanBiasY(0), 0.0);
    PhaseImage b = constant(2, 2, 1.f);
    b.bias.assign(4, 0.3f);
    f.addPhase(b);
    f.addPhase(constant(2, 2, 1.f));
    ASSERT_TRUE(f.hasBias());
    EXPECT_NEAR(f.meanBiasY(3), 0.1, 1e-7);  // bias {0, 0.3, 0}
    // The block holds the 4 pixels: its sums {0, 1.2, 0}, mean 0.4, standard error
    // sqrt(0.48 / 3) = 0.4, so the figure is 0 (0.4² - 0.4²) over the block's luminance 4.
    EXPECT_NEAR(f.relativeBias(), 0.0, 1e-7);
}

TEST(Film, MergingAndRebuildingKeepTheBiasAccumulators) {
    const Film whole = biasedFilm(12, 0.05, 0.2, false, 7);
    // The same phases in two films (the generator's sequence split after phase 5).
    Film a(16, 16, {}), b(16, 16, {});
    {
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 0.2);
        for (int p = 0; p < 12; ++p) {
            PhaseImage img = constant(16, 16, 1.f);
            img.bias.assign(256, 0.f);
            for (int i = 0; i < 16; ++i) noise(rng);  // the shared draws biasedFilm makes
            for (float& v : img.bias) v = static_cast<float>(0.05 + noise(rng));
            (p < 5 ? a : b).addPhase(img);
        }
    }
    a.merge(b);
    EXPECT_NEAR(a.relativeBias(), whole.relativeBias(), 1e-9);
    EXPECT_NEAR(a.meanBiasY(17), whole.meanBiasY(17), 1e-9);
    const Film c =
        Film::fromAccumulators(16, 16, a.viewMask(), a.phases(), a.sumRgb(), a.meanYs(), a.m2Ys(),
                               a.meanBiases(), a.blockMeanBiases(), a.blockM2Biases());
    EXPECT_EQ(c.relativeBias(), a.relativeBias());
    // A film without bias merged into one with it: its phases were unbiased.
    Film plain(16, 16, {});
    for (int p = 0; p < 12; ++p) plain.addPhase(constant(16, 16, 1.f));
    Film mixed = whole;
    mixed.merge(plain);
    EXPECT_NEAR(mixed.meanBiasY(17), whole.meanBiasY(17) / 2, 1e-9);
    EXPECT_THROW(Film::fromAccumulators(16, 16, a.viewMask(), a.phases(), a.sumRgb(), a.meanYs(),
                                        a.m2Ys(), a.meanBiases(), {}, {}),
                 std::exception);
}
