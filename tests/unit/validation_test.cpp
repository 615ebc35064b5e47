// The validation suite's statistics: region estimates from phase means, the time-budget
// read-off, the pass rule and the coverage table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/core/stopwatch.h"
#include "imphoton/core/student_t.h"
#include "imphoton/render/renderer.h"
#include "imphoton/study/validation.h"

using namespace imphoton;
using namespace imphoton::study;

TEST(Validation, RegionEstimateIsTheMeanOfPhaseMeansWithItsErrorBar) {
    PhaseSeries s{{1, 2, 3, 4, 6}, {1, 2, 3, 4, 5}, {}};
    const RegionEstimate e = estimateFromPhases(s, 5);
    EXPECT_EQ(e.phases, 5);
    EXPECT_NEAR(e.mean, 3.2, 1e-12);
    // Sample variance 3.7 over 5 phases, widened by Student's t with 4 degrees of freedom.
    EXPECT_NEAR(e.stdErr, meanErrorBar(3.7, 5, 3.2), 1e-12);
    EXPECT_NEAR(e.stdErr / errorBarFactor(5), std::sqrt(3.7 / 5), 1e-6);
    // The first two phases only.
    const RegionEstimate two = estimateFromPhases(s, 2);
    EXPECT_NEAR(two.mean, 1.5, 1e-12);
    EXPECT_NEAR(two.stdErr, std::sqrt(0.5 / 2) * errorBarFactor(2), 1e-6);
    EXPECT_TRUE(std::isinf(estimateFromPhases(s, 1).stdErr));
}

TEST(Validation, ABudgetReadsOffThePhasesARunOfThatBudgetRenders) {
    // Phases of 0.3 s: after phase 3 (0.9 s) the next would end at 1.2 s > 1 s.
    PhaseSeries s{{1, 1, 1, 1, 1, 1, 1, 1}, {0.3, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4}, {}};
    EXPECT_EQ(phasesWithinBudget(s, 1.0), 3);
    EXPECT_EQ(phasesWithinBudget(s, 2.0), 6);
    EXPECT_EQ(phasesWithinBudget(s, 100.0), 8);  // the whole series
    // The renderer's rule itself: never before phase 2.
    EXPECT_FALSE(timeBudgetReached(5.0, 1, 1.0));
    EXPECT_TRUE(timeBudgetReached(0.9, 3, 1.0));
    EXPECT_FALSE(timeBudgetReached(0.6, 2, 1.0));
}

TEST(Validation, ACasePassesWithinThreeErrorBarsOfAnInformativeEstimate) {
    EXPECT_TRUE(validationPasses({100.2, 0.1, 10}, 100));   // 2 bars off
    EXPECT_FALSE(validationPasses({100.4, 0.1, 10}, 100));  // 4 bars off
    EXPECT_FALSE(validationPasses({100, 6, 10}, 100));      // a 6 % bar says nothing
    EXPECT_TRUE(validationPasses({104, 4.9, 10}, 100));     // honest and within 5 %
    // A bias estimate widens the error: 4 bars off, but within 3 of bar and bias together.
    EXPECT_TRUE(validationPasses({100.4, 0.1, 10, 0.1}, 100));
    EXPECT_FALSE(validationPasses({100, 3, 10, 4.1}, 100));  // together 5.1 %: says nothing
}

TEST(Validation, ThePhotonMethodsBiasEstimateJoinsTheRegionsError) {
    // Phase means 10.0 +- 0.1 and bias estimates of about -0.3 with a little scatter: the bias
    // part is |mean bias| less its own standard error, in quadrature.
    PhaseSeries s{{9.9, 10.1, 10.0, 9.9, 10.1}, {1, 2, 3, 4, 5}, {-0.2, -0.4, -0.3, -0.3, -0.3}};
    const RegionEstimate e = estimateFromPhases(s, 5);
    // Mean bias -0.3, sample variance 0.005, so se² = 0.005 / 5 = 0.001.
    EXPECT_NEAR(e.bias, std::sqrt(0.09 - 0.001), 1e-12);
    EXPECT_NEAR(e.error(), std::hypot(e.stdErr, e.bias), 1e-15);
    // Bias estimates that are all noise leave no bias part.
    PhaseSeries noise{{10, 10, 10, 10}, {1, 2, 3, 4}, {0.5, -0.5, 0.4, -0.4}};
    EXPECT_EQ(estimateFromPhases(noise, 4).bias, 0.0);
    // An unbiased method's series has none.
    EXPECT_EQ(estimateFromPhases(PhaseSeries{{1, 2}, {1, 2}, {}}, 2).bias, 0.0);
    // In the coverage runs, the error and z use both parts, and the bias survives a round trip.
    CoverageSeries c{"case", "cpim", 1, 10.4, 0, s};
    const auto runs = coverageRuns({c}, {100});
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_NEAR(runs[0].estimatedError, e.error() / 10.4, 1e-15);
    EXPECT_NEAR(runs[0].biasError, e.bias / 10.4, 1e-15);
    EXPECT_NEAR(runs[0].z, (10.0 - 10.4) / e.error(), 1e-12);
    const std::string path = ::testing::TempDir() + "coverage_bias.json";
    std::ofstream(path) << coverageJson(coverageRows(runs), runs, {c});
    EXPECT_EQ(readCoverageSeries(path)[0].series.biases, s.biases);
    std::filesystem::remove(path);
}

TEST(Validation, CoverageRowsCountRunsWithinOneTwoThreeAndBeyondFour) {
    std::vector<CoverageRun> runs;
    const double zs[] = {0.5, -1.5, 2.5, -3.5, 4.5};
    for (double z : zs) {
        CoverageRun r;
        r.caseName = "case " + std::to_string(z);
        r.method = "pt";
        r.seed = 3;
        r.timeS = 2;
        r.z = z;
        r.pass = std::fabs(z) <= 3;
        runs.push_back(r);
    }
    runs.push_back(runs[0]);
    runs.back().method = "cpim";
    const auto rows = coverageRows(runs);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].method, "cpim");  // by method, then time
    const CoverageRow& pt = rows[1];
    EXPECT_EQ(pt.runs, 5);
    EXPECT_EQ(pt.within1, 1);
    EXPECT_EQ(pt.within2, 2);
    EXPECT_EQ(pt.within3, 3);
    EXPECT_EQ(pt.beyond4, 1);
    EXPECT_EQ(pt.failed, 2);
    EXPECT_DOUBLE_EQ(pt.worstZ, 4.5);
    EXPECT_NE(coverageMarkdown(rows).find("| pt | 2 | 5 | 20.0 % | 40.0 % | 60.0 % | 1 | 2 |"),
              std::string::npos)
        << coverageMarkdown(rows);
}

TEST(Validation, CoverageSeriesRoundTripAndDamagedFilesAreClearErrors) {
    CoverageSeries c{"case a", "pm", 4, 2.0, 0, {{1.9, 2.1, 2.0}, {0.5, 1.0, 1.5}, {}}};
    const auto runs = coverageRuns({c}, {1, 2});
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].phases, 2);
    EXPECT_EQ(runs[1].phases, 3);
    const std::string path = ::testing::TempDir() + "coverage.json";
    std::ofstream(path) << coverageJson(coverageRows(runs), runs, {c});
    const auto back = readCoverageSeries(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].series.means, c.series.means);
    EXPECT_EQ(back[0].series.times, c.series.times);
    EXPECT_EQ(back[0].seed, 4u);
    std::ofstream(path) << R"({"series": [{"case": "a", "method": "pt"}]})";
    try {
        readCoverageSeries(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      ": series[0]: needs case, method, seed, analytic, dropped_samples and "
                      "phase_means and phase_times (and phase_biases, if any) of one length");
    }
    std::filesystem::remove(path);
}
