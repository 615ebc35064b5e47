#pragma once
// Statistics helpers for tests that compare Monte Carlo estimates with closed forms.
#include <cmath>
#include <vector>

#include <functional>

#include "imphoton/render/film.h"
#include "imphoton/render/renderer.h"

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

namespace imphoton::test {

/// Mean of a pixel region with a standard error from the spread of its per-phase values.
/// Pixels of one phase are correlated in the photon methods (they share the phase's light
/// paths), so the error of a region mean must come from phase-to-phase scatter, not from the
/// per-pixel errors. Install `callback()` as the render's PhaseCallback.
class RegionTracker {
  public:
    template <class Pred>
    explicit RegionTracker(Pred include) : m_include(include) {}

    PhaseCallback callback() {
        return [this](const RenderResult& r, const RenderSettings&) {
            double s = 0;
            size_t n = 0;
            for (int y = 0; y < r.film.height(); ++y)
                for (int x = 0; x < r.film.width(); ++x)
                    if (m_include(x, y))
                        s += r.film.meanY(static_cast<size_t>(y) * r.film.width() + x), ++n;
            const double cumulative = n ? s / static_cast<double>(n) : 0.0;
            const int p = r.film.phases();
            m_perPhase.push_back(p * cumulative -
                                 (p - 1) * m_lastCumulative);  // this phase's region mean
            m_lastCumulative = cumulative;
        };
    }
    RegionEstimate estimate() const {
        RegionEstimate e;
        const double p = static_cast<double>(m_perPhase.size());
        for (double v : m_perPhase) e.mean += v / p;
        double ss = 0;
        for (double v : m_perPhase) ss += (v - e.mean) * (v - e.mean);
        e.stdErr = p > 1 ? std::sqrt(ss / (p - 1) / p) : 0.0;
        e.pixels = m_perPhase.size();
        return e;
    }

  private:
    std::function<bool(int, int)> m_include;
    std::vector<double> m_perPhase;
    double m_lastCumulative = 0;
};

}  // namespace imphoton::test
