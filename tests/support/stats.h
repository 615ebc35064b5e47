#pragma once
// Statistics helpers for tests that compare Monte Carlo estimates with closed forms.
#include <cmath>
#include <vector>

#include "imphoton/render/film.h"

namespace imphoton::test {

/// Mean luminance over a set of pixels and the standard error of that mean, from the
/// film's per-pixel standard errors (pixels are independent estimates).
struct RegionEstimate {
    double mean = 0, stdErr = 0;
    size_t pixels = 0;
};

template <class Pred>
RegionEstimate regionMean(const Film& film, Pred include) {
    RegionEstimate r;
    double se2 = 0;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            if (!include(x, y)) continue;
            const size_t i = static_cast<size_t>(y) * film.width() + x;
            r.mean += film.meanY(i);
            se2 += film.stdErrY(i) * film.stdErrY(i);
            ++r.pixels;
        }
    if (r.pixels) {
        r.mean /= static_cast<double>(r.pixels);
        r.stdErr = std::sqrt(se2) / static_cast<double>(r.pixels);
    }
    return r;
}

/// Pearson chi-square statistic's upper critical value for `dof` degrees of freedom at a
/// significance of about 1e-4 (Wilson–Hilferty approximation, z = 3.72).
inline double chi2Critical(int dof) {
    const double k = dof, z = 3.72;
    const double a = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

}  // namespace imphoton::test
