#include "imphoton/render/film.h"

#include <cmath>
#include <limits>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/core/student_t.h"

namespace imphoton {

Film::Film(int width, int height, std::vector<uint8_t> view)
    : m_width(width), m_height(height), m_view(std::move(view)) {
    const size_t n = static_cast<size_t>(width) * height;
    if (m_view.size() != n) m_view.assign(n, 1);
    m_sumRgb.assign(3 * n, 0.0);
    m_meanY.assign(n, 0.0);
    m_m2Y.assign(n, 0.0);
}

void Film::addPhase(const PhaseImage& img) {
    ++m_phases;
    const double p = m_phases;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        const Rgb& c = img.pixels[i];
        m_sumRgb[3 * i] += double{c.r};
        m_sumRgb[3 * i + 1] += double{c.g};
        m_sumRgb[3 * i + 2] += double{c.b};
        const double y = c.luminance();
        const double delta = y - m_meanY[i];
        m_meanY[i] += delta / p;
        m_m2Y[i] += delta * (y - m_meanY[i]);
    }
}

void Film::merge(const Film& o) {
    if (o.m_width != m_width || o.m_height != m_height)
        throw InputError("film merge: images differ in size or view (" + std::to_string(m_width) +
                         " x " + std::to_string(m_height) + " and " + std::to_string(o.m_width) +
                         " x " + std::to_string(o.m_height) + ")");
    if (o.m_phases == 0) return;
    if (m_phases == 0) {
        *this = o;
        return;
    }
    if (o.m_view != m_view) throw InputError("film merge: the view masks differ");
    const double na = m_phases, nb = o.m_phases, n = na + nb;
    for (size_t i = 0; i < m_meanY.size(); ++i) {
        const double delta = o.m_meanY[i] - m_meanY[i];
        m_meanY[i] += delta * nb / n;
        m_m2Y[i] += o.m_m2Y[i] + delta * delta * na * nb / n;
    }
    for (size_t i = 0; i < m_sumRgb.size(); ++i) m_sumRgb[i] += o.m_sumRgb[i];
    m_phases += o.m_phases;
}

Film Film::fromAccumulators(int width, int height, std::vector<uint8_t> view, int phases,
                            std::vector<double> sumRgb, std::vector<double> meanY,
                            std::vector<double> m2Y) {
    const size_t n = static_cast<size_t>(width) * height;
    if (width <= 0 || height <= 0 || phases < 0 || view.size() != n || sumRgb.size() != 3 * n ||
        meanY.size() != n || m2Y.size() != n)
        throw InputError("film: accumulators do not match a " + std::to_string(width) + " x " +
                         std::to_string(height) + " image");
    Film f;
    f.m_width = width;
    f.m_height = height;
    f.m_phases = phases;
    f.m_view = std::move(view);
    f.m_sumRgb = std::move(sumRgb);
    f.m_meanY = std::move(meanY);
    f.m_m2Y = std::move(m2Y);
    return f;
}

Rgb Film::mean(size_t i) const {
    if (m_phases == 0) return {};
    const double inv = 1.0 / m_phases;
    return {static_cast<float>(m_sumRgb[3 * i] * inv),
            static_cast<float>(m_sumRgb[3 * i + 1] * inv),
            static_cast<float>(m_sumRgb[3 * i + 2] * inv)};
}

double Film::stdErrY(size_t i) const {
    if (m_phases < 2) return std::numeric_limits<double>::infinity();
    return meanErrorBar(m_m2Y[i] / (m_phases - 1), m_phases, m_meanY[i]);
}

double Film::meanImageLuminance() const {
    double s = 0;
    size_t n = 0;
    for (size_t i = 0; i < m_meanY.size(); ++i)
        if (m_view[i]) s += m_meanY[i], ++n;
    return n ? s / static_cast<double>(n) : 0.0;
}

double Film::relativeError() const {
    if (m_phases < 2) return std::numeric_limits<double>::infinity();
    const double floor = 0.01 * meanImageLuminance();
    double s = 0;
    size_t n = 0;
    for (size_t i = 0; i < m_meanY.size(); ++i) {
        if (!m_view[i] || !(m_meanY[i] > 0)) continue;
        const double rel = stdErrY(i) / std::max(m_meanY[i], floor);
        s += rel * rel;
        ++n;
    }
    return n ? std::sqrt(s / static_cast<double>(n)) : 0.0;
}

double Film::fractionAbove(double target) const {
    if (m_phases < 2) return 1.0;
    const double floor = 0.01 * meanImageLuminance();
    size_t above = 0, n = 0;
    for (size_t i = 0; i < m_meanY.size(); ++i) {
        if (!m_view[i] || !(m_meanY[i] > 0)) continue;
        ++n;
        if (stdErrY(i) / std::max(m_meanY[i], floor) > target) ++above;
    }
    return n ? static_cast<double>(above) / static_cast<double>(n) : 0.0;
}

}  // namespace imphoton
