#pragma once
// Piecewise-constant 1D and 2D distributions (tabulated CDFs), used for power-proportional
// light selection, triangle selection on emitters and environment-map importance sampling.
#include <cstddef>
#include <vector>

#include "imphoton/core/vec.h"

namespace imphoton {

class Distribution1D {
  public:
    Distribution1D() = default;
    /// weights must be finite and >= 0; if they sum to 0 the distribution is uniform.
    explicit Distribution1D(std::vector<double> weights);

    size_t size() const { return m_pmf.size(); }
    bool empty() const { return m_pmf.empty(); }
    double total() const { return m_total; }
    float pmf(size_t i) const { return m_pmf[i]; }
    /// Index drawn with probability pmf(i); `remapped` receives u rescaled to [0,1) within the bin.
    size_t sample(float u, float* remapped = nullptr) const;

  private:
    static constexpr size_t kCountedBins = 16;
    std::vector<float> m_pmf;
    std::vector<double>
        m_cdf;  // size n+1, double so that 10^6 bins with 1e9 dynamic range stay exact
    double m_total = 0;
};

/// Rows (v) by columns (u); pdf with respect to the unit square.
class Distribution2D {
  public:
    Distribution2D() = default;
    Distribution2D(const std::vector<double>& weights, int width, int height);
    Vec2 sample(Vec2 u, float* pdf) const;
    float pdf(Vec2 uv) const;
    int width() const { return m_width; }
    int height() const { return m_height; }

  private:
    int m_width = 0, m_height = 0;
    std::vector<Distribution1D> m_rows;
    Distribution1D m_marginal;
};

}  // namespace imphoton
