#include "imphoton/core/distribution.h"

#include <algorithm>

namespace imphoton {

Distribution1D::Distribution1D(std::vector<double> weights) {
    const size_t n = weights.size();
    m_cdf.assign(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) m_cdf[i + 1] = m_cdf[i] + std::max(0.0, weights[i]);
    m_total = m_cdf[n];
    m_pmf.resize(n);
    for (size_t i = 0; i < n; ++i) {
        if (m_total > 0) {
            m_pmf[i] = static_cast<float>(std::max(0.0, weights[i]) / m_total);
            m_cdf[i + 1] /= m_total;
        } else {
            m_pmf[i] = 1.0f / static_cast<float>(n);
            m_cdf[i + 1] = static_cast<double>(i + 1) / static_cast<double>(n);
        }
    }
    if (n > 0) m_cdf[n] = 1.0;
}

size_t Distribution1D::sample(float u, float* remapped) const {
    if (m_pmf.size() == 1) {  // one light, one triangle: the common case needs no search
        if (remapped) *remapped = u;
        return 0;
    }
    // First bin whose upper CDF bound exceeds u; empty bins are never chosen. Few bins (the
    // triangles of a lamp, a handful of lights) are counted without branches: u is random,
    // so every branch of a search would be mispredicted half the time.
    const double ud = static_cast<double>(u);
    size_t i;
    if (m_pmf.size() <= kCountedBins) {
        i = 0;
        for (size_t k = 1; k < m_pmf.size(); ++k) i += ud >= m_cdf[k];
    } else {
        const auto it = std::upper_bound(m_cdf.begin() + 1, m_cdf.end(), ud);
        i = static_cast<size_t>(it - m_cdf.begin()) - 1;
    }
    i = std::min(i, m_pmf.size() - 1);
    while (m_pmf[i] == 0.f && i > 0) --i;  // only reached through rounding at the top end
    if (remapped) {
        const double width = m_cdf[i + 1] - m_cdf[i];
        const double r = width > 0 ? (ud - m_cdf[i]) / width : 0.5;
        *remapped = std::clamp(static_cast<float>(r), 0.f, 0x1.fffffep-1f);
    }
    return i;
}

Distribution2D::Distribution2D(const std::vector<double>& weights, int width, int height)
    : m_width(width), m_height(height) {
    std::vector<double> rowTotals(height);
    m_rows.reserve(height);
    for (int y = 0; y < height; ++y) {
        std::vector<double> row(weights.begin() + static_cast<ptrdiff_t>(y) * width,
                                weights.begin() + static_cast<ptrdiff_t>(y + 1) * width);
        m_rows.emplace_back(std::move(row));
        rowTotals[y] = m_rows.back().total();
    }
    m_marginal = Distribution1D(std::move(rowTotals));
}

Vec2 Distribution2D::sample(Vec2 u, float* pdf) const {
    float rv, ru;
    const size_t y = m_marginal.sample(u.y, &rv);
    const size_t x = m_rows[y].sample(u.x, &ru);
    if (pdf) *pdf = m_marginal.pmf(y) * m_rows[y].pmf(x) * static_cast<float>(m_width * m_height);
    return {(static_cast<float>(x) + ru) / static_cast<float>(m_width),
            (static_cast<float>(y) + rv) / static_cast<float>(m_height)};
}

float Distribution2D::pdf(Vec2 uv) const {
    const int x = std::clamp(static_cast<int>(uv.x * static_cast<float>(m_width)), 0, m_width - 1);
    const int y =
        std::clamp(static_cast<int>(uv.y * static_cast<float>(m_height)), 0, m_height - 1);
    return m_marginal.pmf(y) * m_rows[y].pmf(x) * static_cast<float>(m_width * m_height);
}

}  // namespace imphoton
