#include "imphoton/render/film.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/core/student_t.h"

namespace imphoton {

namespace {
// Welford's update of a running mean and M2 with the p-th value x.
void addToRunning(double& mean, double& m2, double x, double p) {
    const double delta = x - mean;
    mean += delta / p;
    m2 += delta * (x - mean);
}
}  // namespace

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
        addToRunning(m_meanY[i], m_m2Y[i], c.luminance(), p);
    }
    // Bias: the phases before the first estimate, and phases without one, count as zero.
    const size_t n = m_meanY.size();
    if (img.bias.size() == n && m_meanB.empty()) startBias();
    if (m_meanB.empty()) return;
    const bool has = img.bias.size() == n;
    std::vector<double> blockSum(blocks(), 0.0);
    for (size_t i = 0; i < n; ++i) {
        const double b = has ? double{img.bias[i]} : 0.0;
        m_meanB[i] += (b - m_meanB[i]) / p;
        if (m_view[i]) blockSum[blockOf(i)] += b;
    }
    for (size_t k = 0; k < blockSum.size(); ++k)
        addToRunning(m_blockMeanB[k], m_blockM2B[k], blockSum[k], p);
}

void Film::startBias() {
    m_meanB.assign(m_meanY.size(), 0.0);
    m_blockMeanB.assign(blocks(), 0.0);
    m_blockM2B.assign(blocks(), 0.0);
}

size_t Film::blocksOf(int width, int height) {
    const size_t bw = (static_cast<size_t>(std::max(0, width)) + kBiasBlock - 1) / kBiasBlock;
    const size_t bh = (static_cast<size_t>(std::max(0, height)) + kBiasBlock - 1) / kBiasBlock;
    return bw * bh;
}

size_t Film::blockOf(size_t pixel) const {
    const size_t w = static_cast<size_t>(m_width);
    const size_t bw = (w + kBiasBlock - 1) / kBiasBlock;
    return (pixel / w / kBiasBlock) * bw + (pixel % w) / kBiasBlock;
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
    auto combine = [&](std::vector<double>& mean, std::vector<double>& m2,
                       const std::vector<double>& oMean, const std::vector<double>& oM2) {
        for (size_t i = 0; i < mean.size(); ++i) {
            const double oMeanI = oMean.empty() ? 0.0 : oMean[i];
            const double delta = oMeanI - mean[i];
            mean[i] += delta * nb / n;
            m2[i] += (oM2.empty() ? 0.0 : oM2[i]) + delta * delta * na * nb / n;
        }
    };
    combine(m_meanY, m_m2Y, o.m_meanY, o.m_m2Y);
    if (!m_meanB.empty() || !o.m_meanB.empty()) {
        // A film without bias estimates had zero bias in every phase.
        if (m_meanB.empty()) startBias();
        for (size_t i = 0; i < m_meanB.size(); ++i)
            m_meanB[i] += ((o.m_meanB.empty() ? 0.0 : o.m_meanB[i]) - m_meanB[i]) * nb / n;
        combine(m_blockMeanB, m_blockM2B, o.m_blockMeanB, o.m_blockM2B);
    }
    for (size_t i = 0; i < m_sumRgb.size(); ++i) m_sumRgb[i] += o.m_sumRgb[i];
    m_phases += o.m_phases;
}

Film Film::fromAccumulators(int width, int height, std::vector<uint8_t> view, int phases,
                            std::vector<double> sumRgb, std::vector<double> meanY,
                            std::vector<double> m2Y, std::vector<double> meanBias,
                            std::vector<double> blockMeanBias, std::vector<double> blockM2Bias) {
    const size_t n = static_cast<size_t>(width) * height;
    const size_t blocks = blocksOf(width, height);
    const bool biasFits =
        (meanBias.empty() && blockMeanBias.empty() && blockM2Bias.empty()) ||
        (meanBias.size() == n && blockMeanBias.size() == blocks && blockM2Bias.size() == blocks);
    if (width <= 0 || height <= 0 || phases < 0 || view.size() != n || sumRgb.size() != 3 * n ||
        meanY.size() != n || m2Y.size() != n || !biasFits)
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
    f.m_meanB = std::move(meanBias);
    f.m_blockMeanB = std::move(blockMeanBias);
    f.m_blockM2B = std::move(blockM2Bias);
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

double Film::relativeBias() const {
    if (m_phases < 2) return std::numeric_limits<double>::infinity();
    if (m_meanB.empty()) return 0.0;
    const double floor = 0.01 * meanImageLuminance();
    std::vector<double> blockY(blocks(), 0.0), blockPixels(blocks(), 0.0);
    for (size_t i = 0; i < m_meanY.size(); ++i) {
        if (!m_view[i] || !(m_meanY[i] > 0)) continue;
        blockY[blockOf(i)] += std::max(m_meanY[i], floor);
        blockPixels[blockOf(i)] += 1;
    }
    const double p = m_phases;
    double s = 0, pixels = 0;
    for (size_t k = 0; k < blockY.size(); ++k) {
        if (!(blockPixels[k] > 0)) continue;
        // The squared standard error of the block's mean bias: unbiased for its variance.
        const double se2 = m_blockM2B[k] / (p * (p - 1));
        const double b = m_blockMeanB[k];
        s += blockPixels[k] * (b * b - se2) / (blockY[k] * blockY[k]);
        pixels += blockPixels[k];
    }
    return pixels > 0 && s > 0 ? std::sqrt(s / pixels) : 0.0;
}

double Film::totalRelativeError() const {
    return std::hypot(relativeError(), relativeBias());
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
