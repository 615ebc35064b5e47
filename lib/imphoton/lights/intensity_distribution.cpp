#include "imphoton/lights/intensity_distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/core/math.h"

namespace imphoton {
namespace {

/// The Hermite slope at a node from the secants on either side (dPrev over hPrev, dNext over
/// hNext); a missing side gives the other secant. Zero at extrema keeps the curve monotone.
double pchipSlope(bool hasPrev, double hPrev, double dPrev, bool hasNext, double hNext,
                  double dNext) {
    if (!hasPrev) return hasNext ? dNext : 0.0;
    if (!hasNext) return dPrev;
    if (dPrev * dNext <= 0.0) return 0.0;
    const double w1 = 2.0 * hNext + hPrev, w2 = hNext + 2.0 * hPrev;
    return (w1 + w2) / (w1 / dPrev + w2 / dNext);
}

double hermite(double y0, double y1, double d0, double d1, double h, double t) {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * y1 +
           (t3 - t2) * h * d1;
}

/// Index i of the interval [x[i], x[i+1]] holding v (x increasing, v inside).
size_t interval(const std::vector<double>& x, double v) {
    const auto it = std::upper_bound(x.begin(), x.end(), v);
    const auto i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, it - x.begin() - 1));
    return std::min(i, x.size() - 2);
}

void checkAngles(const std::vector<double>& a, const std::string& src, const char* what) {
    for (size_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(a[i])) throw InputError(src + ": a " + what + " angle is not finite");
        if (i > 0 && !(a[i] > a[i - 1]))
            throw InputError(src + ": the " + what + " angles must increase (" +
                             std::to_string(a[i - 1]) + " then " + std::to_string(a[i]) + ")");
    }
}

}  // namespace

IntensityDistribution::IntensityDistribution(PhotometricData data) : m_data(std::move(data)) {
    const std::string& src = m_data.source;
    m_nh = m_data.horizontal.size();
    m_nv = m_data.vertical.size();
    if (m_nh < 1 || m_nv < 2)
        throw InputError(src + ": need at least one horizontal and two vertical angles");
    if (m_data.candela.size() != m_nh * m_nv)
        throw InputError(src + ": the table has " + std::to_string(m_data.candela.size()) +
                         " values, expected " + std::to_string(m_nh * m_nv));
    checkAngles(m_data.horizontal, src, "horizontal");
    checkAngles(m_data.vertical, src, "vertical");
    for (double c : m_data.candela)
        if (!std::isfinite(c) || c < 0)
            throw InputError(src + ": candela values must be finite and >= 0");
    const bool typeC = m_data.type == PhotometryType::C;
    const double vLo = typeC ? 0 : -90, vHi = typeC ? 180 : 90;
    if (m_data.vertical.front() < vLo - 1e-9 || m_data.vertical.back() > vHi + 1e-9)
        throw InputError(src + ": vertical angles must lie in [" + std::to_string(int(vLo)) + ", " +
                         std::to_string(int(vHi)) + "]");
    const double hLo = typeC ? 0 : (m_data.type == PhotometryType::B ? -90 : -180);
    const double hHi = typeC ? 360 : -hLo;
    if (m_data.horizontal.front() < hLo - 1e-9 || m_data.horizontal.back() > hHi + 1e-9)
        throw InputError(src + ": horizontal angles must lie in [" + std::to_string(int(hLo)) +
                         ", " + std::to_string(int(hHi)) + "]");
    m_periodic =
        typeC && m_nh >= 2 && m_data.horizontal.front() == 0 && m_data.horizontal.back() == 360;
    if (typeC && !m_periodic)
        throw InputError(src + ": type C planes must cover 0 to 360 degrees once unfolded");
    for (double c : m_data.candela) m_max = std::max(m_max, c);

    // Slopes along the vertical angles, per plane.
    const std::vector<double>& v = m_data.vertical;
    m_slopeV.assign(m_nh * m_nv, 0.0);
    for (size_t i = 0; i < m_nh; ++i) {
        const double* y = &m_data.candela[i * m_nv];
        for (size_t j = 0; j < m_nv; ++j) {
            const bool p = j > 0, n = j + 1 < m_nv;
            const double hp = p ? v[j] - v[j - 1] : 0, hn = n ? v[j + 1] - v[j] : 0;
            m_slopeV[i * m_nv + j] = pchipSlope(p, hp, p ? (y[j] - y[j - 1]) / hp : 0, n, hn,
                                                n ? (y[j + 1] - y[j]) / hn : 0);
        }
    }
    buildSampler();
}

double IntensityDistribution::planeValue(size_t plane, size_t j, double v) const {
    const std::vector<double>& x = m_data.vertical;
    const double* y = &m_data.candela[plane * m_nv];
    const double* d = &m_slopeV[plane * m_nv];
    const double h = x[j + 1] - x[j];
    return hermite(y[j], y[j + 1], d[j], d[j + 1], h, (v - x[j]) / h);
}

double IntensityDistribution::at(double hDeg, double vDeg) const {
    const std::vector<double>& hx = m_data.horizontal;
    const std::vector<double>& vx = m_data.vertical;
    if (!(vDeg >= vx.front() && vDeg <= vx.back())) return 0.0;
    const size_t j = interval(vx, vDeg);
    if (m_periodic) {
        hDeg = std::fmod(hDeg, 360.0);
        if (hDeg < 0) hDeg += 360.0;
    } else if (!(hDeg >= hx.front() && hDeg <= hx.back())) {
        return 0.0;
    }
    const size_t i = interval(hx, hDeg);
    const double y0 = planeValue(i, j, vDeg), y1 = planeValue(i + 1, j, vDeg);
    const double h = hx[i + 1] - hx[i];
    const double s = (y1 - y0) / h;
    // Neighbouring planes (wrapping at 360 for type C, where the last plane repeats the first).
    bool hasPrev = i > 0, hasNext = i + 2 < m_nh;
    size_t ip = hasPrev ? i - 1 : 0, in = hasNext ? i + 2 : 0;
    double hp = hasPrev ? hx[i] - hx[ip] : 0, hn = hasNext ? hx[in] - hx[i + 1] : 0;
    if (m_periodic && m_nh >= 3) {
        if (!hasPrev) ip = m_nh - 2, hp = 360.0 - hx[ip], hasPrev = true;
        if (!hasNext) in = 1, hn = hx[1], hasNext = true;
    }
    const double yp = hasPrev ? planeValue(ip, j, vDeg) : 0;
    const double yn = hasNext ? planeValue(in, j, vDeg) : 0;
    const double d0 = pchipSlope(hasPrev, hp, hasPrev ? (y0 - yp) / hp : 0, true, h, s);
    const double d1 = pchipSlope(true, h, s, hasNext, hn, hasNext ? (yn - y1) / hn : 0);
    return std::max(0.0, hermite(y0, y1, d0, d1, h, (hDeg - hx[i]) / h));
}

double IntensityDistribution::intensity(Vec3 d) const {
    const double x = d.x, y = d.y, z = std::clamp<double>(d.z, -1, 1);
    switch (m_data.type) {
        case PhotometryType::C:
            return at(std::atan2(y, x) / kRadPerDeg, std::acos(-z) / kRadPerDeg);
        case PhotometryType::A:
            return at(std::atan2(-y, x) / kRadPerDeg, std::asin(z) / kRadPerDeg);
        case PhotometryType::B:
            return at(std::asin(std::clamp(-y, -1.0, 1.0)) / kRadPerDeg,
                      std::atan2(z, x) / kRadPerDeg);
    }
    return 0.0;
}

Vec3 IntensityDistribution::direction(double a, double mu) const {
    const double c = std::sqrt(std::max(0.0, 1.0 - mu * mu));
    const auto f = [](double v) { return static_cast<float>(v); };
    switch (m_data.type) {
        case PhotometryType::C:
            return {f(c * std::cos(a)), f(c * std::sin(a)), f(mu)};
        case PhotometryType::A:
            return {f(c * std::cos(a)), f(-c * std::sin(a)), f(mu)};
        case PhotometryType::B:
            return {f(c * std::cos(a)), f(-mu), f(c * std::sin(a))};
    }
    return {};
}

void IntensityDistribution::buildSampler() {
    const std::vector<double>& hx = m_data.horizontal;
    const std::vector<double>& vx = m_data.vertical;
    const bool typeB = m_data.type == PhotometryType::B;
    // The polar measure: type C mu = -cos(gamma), type A mu = sin(V), type B mu = sin(H).
    const auto measure = [&](double polarDeg) {
        return m_data.type == PhotometryType::C ? -std::cos(polarDeg * kRadPerDeg)
                                                : std::sin(polarDeg * kRadPerDeg);
    };
    // A single plane (rotational symmetry in type A or B is not defined): sample as type C
    // does after unfolding, i.e. this needs two horizontal angles.
    if (m_nh < 2) throw InputError(m_data.source + ": need at least two horizontal angles");
    double step = kSubCellDeg;
    const auto count = [&](double s) {
        size_t n = 0;
        for (size_t i = 0; i + 1 < m_nh; ++i)
            for (size_t j = 0; j + 1 < m_nv; ++j)
                n += static_cast<size_t>(std::ceil((hx[i + 1] - hx[i]) / s)) *
                     static_cast<size_t>(std::ceil((vx[j + 1] - vx[j]) / s));
        return n;
    };
    while (count(step) > kMaxSubCells) step *= 1.5;

    std::vector<double> weights;
    weights.reserve(count(step));
    m_cells.reserve(count(step));
    m_flux = m_downwardFlux = 0;
    for (size_t i = 0; i + 1 < m_nh; ++i) {
        const int nsh = static_cast<int>(std::ceil((hx[i + 1] - hx[i]) / step));
        for (size_t j = 0; j + 1 < m_nv; ++j) {
            const int nsv = static_cast<int>(std::ceil((vx[j + 1] - vx[j]) / step));
            double cellMax = 0;
            for (size_t a : {i, i + 1})
                for (size_t b : {j, j + 1})
                    cellMax = std::max(cellMax, m_data.candela[a * m_nv + b]);
            for (int si = 0; si < nsh; ++si) {
                const double h0 = hx[i] + (hx[i + 1] - hx[i]) * si / nsh;
                const double h1 = hx[i] + (hx[i + 1] - hx[i]) * (si + 1) / nsh;
                for (int sj = 0; sj < nsv; ++sj) {
                    const double v0 = vx[j] + (vx[j + 1] - vx[j]) * sj / nsv;
                    const double v1 = vx[j] + (vx[j + 1] - vx[j]) * (sj + 1) / nsv;
                    const double c = at(0.5 * (h0 + h1), 0.5 * (v0 + v1));
                    const double corners[4] = {at(h0, v0), at(h0, v1), at(h1, v0), at(h1, v1)};
                    double bound = c, sum = 4 * c;
                    for (double k : corners) bound = std::max(bound, k), sum += k;
                    // Never zero where I may not be: a cell with a lit corner is lit inside.
                    if (cellMax > 0) bound = std::max(bound, 1e-3 * cellMax);
                    SubCell sc;
                    if (typeB)  // azimuth V (vertical angles), polar H (horizontal)
                        sc = {v0 * kRadPerDeg, v1 * kRadPerDeg, measure(h0), measure(h1)};
                    else
                        sc = {h0 * kRadPerDeg, h1 * kRadPerDeg, measure(v0), measure(v1)};
                    const double omega = (sc.a1 - sc.a0) * (sc.mu1 - sc.mu0);
                    const double flux = sum / 8.0 * omega;  // corners and centre, Simpson-like
                    m_flux += flux;
                    const Vec3 mid = direction(0.5 * (sc.a0 + sc.a1), 0.5 * (sc.mu0 + sc.mu1));
                    if (mid.z < 0) m_downwardFlux += flux;
                    weights.push_back(bound * omega);
                    m_cells.push_back(sc);
                }
            }
        }
    }
    m_pick = Distribution1D(std::move(weights));
}

Vec3 IntensityDistribution::sample(Vec2 u, float* pdf) const {
    if (!(m_pick.total() > 0)) {
        *pdf = 0;
        return {0, 0, -1};
    }
    float ux;
    const size_t k = m_pick.sample(u.x, &ux);
    const SubCell& c = m_cells[k];
    const double a = c.a0 + (c.a1 - c.a0) * double(ux);
    const double mu = c.mu0 + (c.mu1 - c.mu0) * double(u.y);
    const double omega = (c.a1 - c.a0) * (c.mu1 - c.mu0);
    *pdf = static_cast<float>(double(m_pick.pmf(k)) / omega);
    return direction(a, mu);
}

}  // namespace imphoton
