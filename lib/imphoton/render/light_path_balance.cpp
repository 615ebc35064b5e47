#include "imphoton/render/light_path_balance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "imphoton/core/error.h"

namespace imphoton {

LightPathBalance::LightPathBalance(uint64_t cameraSamples)
    : m_cameraSamples(std::max<uint64_t>(1, cameraSamples)), m_next(m_cameraSamples) {}

std::vector<double> LightPathBalance::state() const {
    // Counts below 2^53 are exact as doubles.
    return {static_cast<double>(m_cameraSamples),
            static_cast<double>(m_next),
            static_cast<double>(m_phases),
            m_a,
            m_b,
            m_te,
            m_tl,
            m_ratio,
            m_events};
}

void LightPathBalance::restore(const std::vector<double>& s) {
    if (s.size() != 9 || s[0] != static_cast<double>(m_cameraSamples) || !(s[1] >= 1) || s[2] < 0)
        throw InputError("resume: the saved light-path balance does not fit this run");
    m_next = static_cast<uint64_t>(s[1]);
    m_phases = static_cast<int>(s[2]);
    m_a = s[3], m_b = s[4], m_te = s[5], m_tl = s[6], m_ratio = s[7], m_events = s[8];
}

void LightPathBalance::update(const PhaseImage& img, const PhaseStats& st, const Film& film) {
    const size_t n = static_cast<size_t>(img.width) * img.height;
    if (img.quarters.size() != 4 * n || st.lightPaths == 0) return;
    const double nE = static_cast<double>(m_cameraSamples);
    const double nL = static_cast<double>(st.lightPaths);
    // Relative to the current image, with the floor of Film::relativeError.
    const double floor = 0.01 * film.meanImageLuminance();
    double sumC = 0, sumL = 0, sumI = 0;
    size_t lit = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!film.hasView(i) || !(film.meanY(i) > 0)) continue;
        // Q[c][l] at 2 c + l
        const double q00 = img.quarters[4 * i], q01 = img.quarters[4 * i + 1],
                     q10 = img.quarters[4 * i + 2], q11 = img.quarters[4 * i + 3];
        const double c = 0.5 * (q00 + q01 - q10 - q11);
        const double l = 0.5 * (q00 - q01 + q10 - q11);
        const double x = 0.5 * (q00 - q01 - q10 + q11);
        const double m = std::max(film.meanY(i), floor);
        const double w = 1.0 / (m * m);
        sumC += w * c * c;
        sumL += w * l * l;
        sumI += w * x * x;
        ++lit;
    }
    if (lit == 0) return;
    const double inv = 1.0 / (4.0 * static_cast<double>(lit));
    // A N_E (the camera main effect per sample) and B (the light paths' share) of this phase,
    // averaged over the last phases: the light side's variance grows as the radii shrink
    // (r² ~ k^(alpha - 1)), so old phases would hold the estimate back.
    const double aNow = (sumC - sumI) * inv * nE, bNow = sumL * inv * nL;
    const double teNow = st.cameraCost, tlNow = st.lightCost / nL;
    ++m_phases;
    const double g = 1.0 / std::min(m_phases, kMemory);
    m_a += g * (aNow - m_a);
    m_b += g * (bNow - m_b);
    m_te += g * (teNow - m_te);
    m_tl += g * (tlNow - m_tl);
    m_events += g * (static_cast<double>(st.lightEvents) - m_events);
    const double pooled = m_events * std::min(m_phases, kMemory);

    const double A = m_a / nE, B = m_b, tE = m_te, tL = m_tl;
    const auto optimum = [&](double b) {
        if (!(b > 0)) return 0.0;  // the light paths add no variance: as few as allowed
        if (!(A > 0)) return std::numeric_limits<double>::infinity();  // only light is noisy
        return std::sqrt(b * tE / (A * tL));
    };
    double target;
    if (!(tL > 0) || !(tE > 0) || !(pooled > 0)) {
        target = nL;  // nothing measured on one side: keep
    } else {
        const double u = kTailFactor / std::sqrt(pooled);
        const double hi = optimum(B * (1 + u)), lo = optimum(B * std::max(0.0, 1 - u));
        target = hi < nL ? hi : lo > nL ? lo : nL;
    }
    m_ratio = optimum(B) / nE;
    const double stepped = std::clamp(target, nL / kMaxStep, nL * kMaxStep);
    const double bounded = std::clamp(stepped, nE * kMinRatio, nE * kMaxRatio);
    m_next = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(bounded)));
}

}  // namespace imphoton
