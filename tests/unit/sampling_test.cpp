// Random streams, distributions and warps: determinism, normalisation, chi-square fits.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "imphoton/core/distribution.h"
#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "support/stats.h"

using namespace imphoton;

TEST(Pcg32, SameSeedPhaseIndexGivesSameStream) {
    Pcg32 a = Pcg32::forPath(7, 3, 12345), b = Pcg32::forPath(7, 3, 12345);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(a.nextU32(), b.nextU32());
}

TEST(Pcg32, NeighbouringPathsAndPhasesDiffer) {
    std::set<uint32_t> firsts;
    for (uint64_t phase = 0; phase < 4; ++phase)
        for (uint64_t i = 0; i < 256; ++i) firsts.insert(Pcg32::forPath(1, phase, i).nextU32());
    EXPECT_EQ(firsts.size(), 1024u);
}

TEST(Pcg32, UniformIsInUnitIntervalWithCorrectMoments) {
    Pcg32 r(42, 54);
    double s = 0, s2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const float u = r.uniform();
        ASSERT_GE(u, 0.f);
        ASSERT_LT(u, 1.f);
        s += u, s2 += double{u} * u;
    }
    EXPECT_NEAR(s / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(s2 / n, 1.0 / 3.0, 0.003);
}

TEST(Distribution1D, SamplesFollowWeightsAndSkipEmptyBins) {
    const std::vector<double> w = {1, 0, 3, 0.5, 0, 1e-3, 5};
    Distribution1D d(w);
    double total = 0;
    for (double x : w) total += x;
    std::vector<int> counts(w.size(), 0);
    Pcg32 r(1, 2);
    const int n = 400000;
    for (int i = 0; i < n; ++i) ++counts[d.sample(r.uniform())];
    double chi2 = 0;
    int dof = -1;
    for (size_t i = 0; i < w.size(); ++i) {
        EXPECT_FLOAT_EQ(d.pmf(i), static_cast<float>(w[i] / total));
        if (w[i] == 0) {
            EXPECT_EQ(counts[i], 0) << "bin " << i;
            continue;
        }
        const double e = n * w[i] / total;
        chi2 += (counts[i] - e) * (counts[i] - e) / e;
        ++dof;
    }
    EXPECT_LT(chi2, test::chi2Critical(dof));
}

TEST(Distribution1D, RemappedUniformStaysInBin) {
    Distribution1D d({2, 1, 1});
    float rem;
    EXPECT_EQ(d.sample(0.25f, &rem), 0u);
    EXPECT_NEAR(rem, 0.5f, 1e-6f);
    EXPECT_EQ(d.sample(0.875f, &rem), 2u);
    EXPECT_NEAR(rem, 0.5f, 1e-6f);
}

TEST(Distribution2D, PdfIntegratesToOneAndMatchesSamples) {
    const int w = 8, h = 4;
    std::vector<double> f(w * h);
    for (int i = 0; i < w * h; ++i) f[i] = 1 + (i * 7) % 5;
    Distribution2D d(f, w, h);
    double integral = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) integral += d.pdf({(x + 0.5f) / w, (y + 0.5f) / h}) / (w * h);
    EXPECT_NEAR(integral, 1.0, 1e-6);
    Pcg32 r(3, 4);
    for (int i = 0; i < 1000; ++i) {
        float p;
        const Vec2 uv = d.sample({r.uniform(), r.uniform()}, &p);
        EXPECT_NEAR(p, d.pdf(uv), 1e-4f * p);
    }
}

// Integrates a direction pdf over the sphere with a fine midpoint rule in (cos theta, phi).
template <class Pdf>
double integrateOverSphere(Pdf pdf, int n = 400) {
    double s = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double z = -1 + 2 * (i + 0.5) / n, phi = 2 * std::numbers::pi * (j + 0.5) / n;
            const double r = std::sqrt(std::max(0.0, 1 - z * z));
            s += pdf(Vec3(static_cast<float>(r * std::cos(phi)),
                          static_cast<float>(r * std::sin(phi)), static_cast<float>(z)));
        }
    return s * 4 * std::numbers::pi / (double(n) * n);
}

TEST(Warps, QuarterPiSinCosMatchesLibm) {
    float worst = 0;
    for (int i = -100000; i <= 100000; ++i) {
        const float x = (kPi / 4.f) * static_cast<float>(i) / 100000.f;
        float s, c;
        sinCosQuarterPi(x, &s, &c);
        worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
    }
    EXPECT_LT(worst, 2e-7f);
    // The disk map built on it: u = (1, 0.75), i.e. (ux, uy) = (1, 0.5), lands at radius 1,
    // theta = pi/4 * 0.5; (0.25, 1) at radius 1, theta = pi/2 - pi/4 * (-0.5).
    const Vec2 e = sampleConcentricDisk({0.25f, 1.f});
    EXPECT_NEAR(e.x, std::cos(kPi / 2 + kPi / 8), 1e-7f);
    EXPECT_NEAR(e.y, std::sin(kPi / 2 + kPi / 8), 1e-7f);
    const Vec2 d = sampleConcentricDisk({1.f, 0.75f});
    EXPECT_NEAR(d.x, std::cos(kPi / 8), 1e-7f);
    EXPECT_NEAR(d.y, std::sin(kPi / 8), 1e-7f);
}

TEST(Warps, PdfsIntegrateToOne) {
    EXPECT_NEAR(integrateOverSphere([](Vec3 w) { return double{cosineHemispherePdf(w.z)}; }), 1.0,
                1e-3);
    EXPECT_NEAR(
        integrateOverSphere([](Vec3 w) { return w.z > 0 ? double{uniformHemispherePdf()} : 0.0; }),
        1.0, 1e-3);
}

TEST(Warps, UniformConeCoversItsSolidAngleUniformly) {
    // Uniform in solid angle within the cone means cos(theta) uniform on [1 - omc, 1]:
    // mean 1 - omc/2, variance omc²/12. Also pdf * solid angle = 1.
    for (float halfAngle : {0.3f, 0.00465f}) {  // a wide cone and the sun's disk
        const float omc = 2.f * std::sin(0.5f * halfAngle) * std::sin(0.5f * halfAngle);
        EXPECT_NEAR(uniformConePdf(omc) * 2 * std::numbers::pi * omc, 1.0, 1e-6);
        Pcg32 r(7, 7);
        double s = 0, s2 = 0;
        const int n = 100000;
        for (int i = 0; i < n; ++i) {
            const Vec3 w = sampleUniformCone({r.uniform(), r.uniform()}, omc);
            const double oneMinusCos = 1.0 - w.z;
            ASSERT_LE(oneMinusCos, omc * 1.0001 + 1e-7);
            s += oneMinusCos, s2 += oneMinusCos * oneMinusCos;
        }
        EXPECT_NEAR(s / n, omc / 2, 0.01 * omc + 2e-8);
        EXPECT_NEAR(s2 / n, omc * omc / 3, 0.02 * omc * omc + 1e-14);
    }
}

TEST(Warps, CosineHemisphereSamplesFitTheirPdf) {
    // Chi-square over equal-area bins in (cos theta, phi).
    const int nz = 10, nphi = 12, n = 240000;
    std::vector<int> counts(nz * nphi, 0);
    Pcg32 r(5, 6);
    for (int i = 0; i < n; ++i) {
        const Vec3 w = sampleCosineHemisphere({r.uniform(), r.uniform()});
        ASSERT_GE(w.z, 0.f);
        float phi = std::atan2(w.y, w.x);
        if (phi < 0) phi += 2 * kPi;
        const int iz = std::min(nz - 1, static_cast<int>(w.z * nz));
        const int ip = std::min(nphi - 1, static_cast<int>(phi / (2 * kPi) * nphi));
        ++counts[iz * nphi + ip];
    }
    double chi2 = 0;
    for (int iz = 0; iz < nz; ++iz) {
        // P(z in [a,b]) for pdf cos/pi = b^2 - a^2.
        const double a = double(iz) / nz, b = double(iz + 1) / nz;
        const double e = n * (b * b - a * a) / nphi;
        for (int ip = 0; ip < nphi; ++ip) chi2 += std::pow(counts[iz * nphi + ip] - e, 2) / e;
    }
    EXPECT_LT(chi2, test::chi2Critical(nz * nphi - 1));
}

TEST(Warps, UniformTriangleHasUniformBarycentrics) {
    Pcg32 r(9, 9);
    double s1 = 0, s2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const Vec2 b = sampleUniformTriangle({r.uniform(), r.uniform()});
        ASSERT_GE(b.x, 0.f);
        ASSERT_GE(b.y, 0.f);
        ASSERT_LE(b.x + b.y, 1.f + 1e-6f);
        s1 += b.x, s2 += b.y;
    }
    // The centroid of a uniform triangle has barycentrics (1/3, 1/3, 1/3).
    EXPECT_NEAR(s1 / n, 1.0 / 3, 0.003);
    EXPECT_NEAR(s2 / n, 1.0 / 3, 0.003);
}
