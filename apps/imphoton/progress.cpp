#include "progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace imphoton::cli {

Progress::Progress(bool enabled) : m_enabled(enabled), m_tty(isatty(STDERR_FILENO) != 0) {}

namespace {
std::string formatSeconds(double s) {
    char buf[32];
    if (s < 0) return "?";
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%.1f s", s);
    else
        std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60),
                      static_cast<int>(s) % 60);
    return buf;
}

// Fraction done, judged by the limit expected to end the run first.
double fractionDone(const RenderResult& r, const RenderSettings& s) {
    const double remaining = estimateRemaining(r, s);
    if (remaining < 0) return 0;
    const double t = r.phases.back().timeS;
    return t / std::max(1e-9, t + remaining);
}
}  // namespace

void Progress::update(const RenderResult& r, const RenderSettings& s) {
    if (!m_enabled || r.phases.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!m_tty && m_printed && now - m_lastPrint < std::chrono::seconds(5)) return;
    m_lastPrint = now;
    m_printed = true;
    const PhaseRecord& p = r.phases.back();
    const double f = std::clamp(fractionDone(r, s), 0.0, 1.0);
    const int width = 24, filled = static_cast<int>(std::lround(f * width));
    std::string bar(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(width - filled), '.');
    char err[32];
    if (std::isfinite(p.estimatedError))
        std::snprintf(err, sizeof err, "%.3g %%", 100.0 * p.estimatedError);
    else
        std::snprintf(err, sizeof err, "--");
    std::fprintf(stderr, "%s[%s] %3.0f%%  phase %d  %d spp  %s  error %s  ETA %s%s",
                 m_tty ? "\r" : "", bar.c_str(), 100.0 * f, p.phase, p.samplesPerPixel,
                 formatSeconds(p.timeS).c_str(), err,
                 formatSeconds(estimateRemaining(r, s)).c_str(), m_tty ? "   " : "\n");
    std::fflush(stderr);
}

void Progress::finish() {
    if (m_enabled && m_tty && m_printed) std::fprintf(stderr, "\n");
}

}  // namespace imphoton::cli
