#include "imphoton/core/student_t.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace imphoton {

namespace {

constexpr int kExactDof = 200;

// Two-sided P(|T| <= t), t >= 0, for integer dof <= kExactDof (Abramowitz & Stegun 26.7.3/4).
double twoSided(double t, int dof) {
    const double theta = std::atan(t / std::sqrt(static_cast<double>(dof)));
    const double s = std::sin(theta), c = std::cos(theta), c2 = c * c;
    if (dof % 2 == 1) {
        double sum = 0, term = c;  // c, (2/3) c^3, (2 4)/(3 5) c^5, ... up to c^(dof-2)
        for (int k = 1; k <= dof - 2; k += 2) {
            sum += term;
            term *= c2 * (k + 1) / (k + 2);
        }
        return 2 / std::numbers::pi * (theta + s * sum);
    }
    double sum = 0, term = 1;  // 1, (1/2) c^2, (1 3)/(2 4) c^4, ... up to c^(dof-2)
    for (int k = 0; k <= dof - 2; k += 2) {
        sum += term;
        term *= c2 * (k + 1) / (k + 2);
    }
    return s * sum;
}

// The normal quantile by bisection of erfc (accuracy far beyond what the error bars need).
double normalQuantile(double q) {
    double lo = -40, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::numbers::sqrt2) < q ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

double studentTCdf(double t, int dof) {
    if (dof > kExactDof) {
        // Cornish-Fisher: the t quantile from the normal's, inverted here for the cdf by
        // bisection on the quantile (monotone in z).
        double lo = -40, hi = 40;
        for (int i = 0; i < 200; ++i) {
            const double z = 0.5 * (lo + hi), n = dof;
            const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
            const double tz = z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
                              (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
            (tz < t ? lo : hi) = z;
        }
        return 0.5 * std::erfc(-0.5 * (lo + hi) / std::numbers::sqrt2);
    }
    const double a = twoSided(std::fabs(t), dof);
    return t >= 0 ? 0.5 * (1 + a) : 0.5 * (1 - a);
}

double studentTQuantile(double q, int dof) {
    if (dof > kExactDof) {
        const double z = normalQuantile(q), n = dof;
        const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
        return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
               (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
    }
    // Bisection on the cdf over a bracket that grows until it holds the quantile.
    double lo = -1, hi = 1;
    while (studentTCdf(lo, dof) > q) lo *= 2;
    while (studentTCdf(hi, dof) < q) hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, std::fabs(hi)); ++i) {
        const double mid = 0.5 * (lo + hi);
        (studentTCdf(mid, dof) < q ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double errorBarFactor(int phases) {
    // Cached: the film asks for it once per pixel.
    static const std::vector<double> table = [] {
        std::vector<double> f(kExactDof + 2, 1.0);
        const double q = 0.5 * std::erfc(-2 / std::numbers::sqrt2);  // Phi(2)
        for (int p = 2; p < static_cast<int>(f.size()); ++p) f[p] = studentTQuantile(q, p - 1) / 2;
        return f;
    }();
    if (phases < 2) return std::numeric_limits<double>::infinity();
    if (phases < static_cast<int>(table.size())) return table[phases];
    // Cornish-Fisher at z = 2 (studentTQuantile's expansion, evaluated without the bisection).
    const double n = phases - 1;
    return (2 + 10 / (4 * n) + 294 / (96 * n * n) + 1098 / (384 * n * n * n)) / 2;
}

double meanErrorBar(double sampleVariance, int phases, double mean) {
    if (phases < 2) return std::numeric_limits<double>::infinity();
    const double se = std::sqrt(std::max(0.0, sampleVariance) / phases) * errorBarFactor(phases);
    return std::hypot(se, kFloatResolution * std::fabs(mean));
}

}  // namespace imphoton
