#pragma once
// Wall-clock time of a run or of one of its steps, and the one rule by which a run stops
// within a time budget (the renderer's phases, the sun-load map's rounds, validate's read-offs).
#include <chrono>

namespace imphoton {

/// Seconds since construction, plus `startS` (a resumed run's clock goes
/// on from the earlier run's time).
class Stopwatch {
  public:
    explicit Stopwatch(double startS = 0) : m_startS(startS) {}
    double seconds() const {
        return m_startS + std::chrono::duration<double>(Clock::now() - m_t0).count();
    }

  private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point m_t0 = Clock::now();
    double m_startS;
};

/// The time-budget rule: after step `step` (1-based: a phase, a round) ended at `timeS` seconds,
/// a run with budget `budgetS` starts no step that would end past the budget, judged from the
/// mean step time so far — from step 2 on, so that every run has the two steps an error
/// estimate needs.
inline bool timeBudgetReached(double timeS, int step, double budgetS) {
    return step >= 2 && timeS + timeS / step > budgetS;
}

}  // namespace imphoton
