// Student's t against published table values, and the error-bar factor's meaning.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/student_t.h"

using namespace imphoton;

TEST(StudentT, QuantilesMatchPublishedTables) {
    // Two-sided 95 % points (e.g. NIST/SEMATECH e-Handbook, table 1.4.2.7; Fisher & Yates).
    EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 2), 4.303, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 3), 3.182, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 10), 2.228, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 30), 2.042, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 100), 1.984, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.995, 5), 4.032, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.95, 20), 1.725, 5e-4);
    // Beyond the closed forms the expansion takes over without a step.
    EXPECT_NEAR(studentTQuantile(0.975, 200), studentTQuantile(0.975, 201), 1e-4);
    EXPECT_NEAR(studentTQuantile(0.975, 1000), 1.962, 5e-4);
    EXPECT_NEAR(studentTQuantile(0.025, 4), -studentTQuantile(0.975, 4), 1e-9);
}

TEST(StudentT, CdfIsTheQuantilesInverse) {
    for (int dof : {1, 2, 3, 7, 8, 50, 199, 200, 201, 5000})
        for (double q : {0.01, 0.3, 0.5, 0.9, 0.99})
            EXPECT_NEAR(studentTCdf(studentTQuantile(q, dof), dof), q, 1e-7)
                << "dof " << dof << " q " << q;
    // dof 1 is the Cauchy distribution: P(T <= 1) = 3/4.
    EXPECT_NEAR(studentTCdf(1, 1), 0.75, 1e-12);
}

TEST(StudentT, ErrorBarFactorHoldsTwoNormalSigmasWorth) {
    // Two error bars of a P-phase mean cover Phi(2) - Phi(-2) = 95.45 % under Student's t.
    const double twoSigma = std::erf(2 / std::sqrt(2.0));
    for (int p : {2, 3, 4, 10, 30, 250, 10000}) {
        const double f = errorBarFactor(p);
        EXPECT_NEAR(studentTCdf(2 * f, p - 1) - studentTCdf(-2 * f, p - 1), twoSigma, 1e-6)
            << p << " phases";
    }
    EXPECT_NEAR(errorBarFactor(2), 6.98, 0.01);
    EXPECT_NEAR(errorBarFactor(4), 1.65, 0.01);
    EXPECT_GT(errorBarFactor(30), 1.03);
    EXPECT_LT(errorBarFactor(30), 1.05);
    EXPECT_TRUE(std::isinf(errorBarFactor(1)));
}

TEST(StudentT, ErrorBarNeverFallsBelowTheFloatFloor) {
    EXPECT_DOUBLE_EQ(meanErrorBar(0, 10, 600), kFloatResolution * 600);
    EXPECT_NEAR(meanErrorBar(4, 4, 1), std::sqrt(4.0 / 4) * errorBarFactor(4), 1e-12);
    EXPECT_TRUE(std::isinf(meanErrorBar(4, 1, 1)));
}
