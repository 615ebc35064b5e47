// The film's per-pixel statistics over phases.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/student_t.h"
#include "imphoton/render/film.h"

using namespace imphoton;

namespace {
PhaseImage constant(int w, int h, float v) {
    PhaseImage p{w, h, std::vector<Rgb>(static_cast<size_t>(w) * h, Rgb(v)), {}};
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
