#pragma once
// The photon methods' "auto" ratio of light paths N_L to camera samples N_E, from the
// measured variance of each side and its cost — what the paper leaves to the user (cpim), and
// what the baseline (pm) deserves as well for a fair comparison.
//
// Every phase splits its camera samples (by sample parity) and its light paths (by path
// parity) into halves and reports the luminance of the four quarter images Q[c][l], each an
// estimate of the phase image from half the samples and half the paths
// (PhaseImage::quarters). With the two-factor variance model of a merging estimator,
//   Var(X) = Va / N_E + Vb / N_L + Vg / (N_E N_L)
// (camera main effect, light main effect, their interaction: a light path helps a camera
// sample only where the two meet; pm's photons gathered at a camera vertex and cpim's
// caustic photons and imphoton hits alike), the contrasts of the quarters are unbiased for
//   C = (Q00 + Q01 - Q10 - Q11) / 2:  E[C²] = 4 (Va / N_E + Vg / (N_E N_L))
//   L = (Q00 - Q01 + Q10 - Q11) / 2:  E[L²] = 4 (Vb / N_L + Vg / (N_E N_L))
//   I = (Q00 - Q01 - Q10 + Q11) / 2:  E[I²] = 4 Vg / (N_E N_L).
// At fixed N_E the phase's variance is A + B / N_L with A = Va / N_E (what more light paths
// cannot remove) and B = Vb + Vg / N_E, and its cost T_E + t_L N_L (the camera side, and
// the work that grows with the light paths: their rays, photon gathering, imphoton hits).
// The error reached in a given time is smallest where (A + B / N_L)(T_E + t_L N_L) is, at
//   N_L* = sqrt(B T_E / (A t_L)).
// Variances are summed over the lit pixels relative to the image's current mean (the error
// the renderer reports is relative); costs are counted (rays and map candidates), not timed,
// so that the same seed gives the same image whatever the machine and its load.
#include <cstdint>
#include <string>
#include <vector>

#include "imphoton/integrators/integrator.h"
#include "imphoton/render/film.h"

namespace imphoton {

class LightPathBalance {
  public:
    /// cameraSamples: N_E of every phase; the first phase uses N_L = N_E.
    explicit LightPathBalance(uint64_t cameraSamples);

    /// Light paths for the next phase. The render loop reads it at the start of a plan block
    /// (render/renderer.h planBlockEnd) and gives every phase of the block as many.
    uint64_t next() const { return m_next; }

    /// Takes in a finished phase (its image must carry quarters) and the film that now
    /// includes it; updates next().
    void update(const PhaseImage& img, const PhaseStats& st, const Film& film);

    /// Estimates after the last update, per camera sample / light path (0 before any).
    double cameraVariance() const { return m_a; }  ///< A N_E: Va, relative, summed over pixels
    double lightVariance() const { return m_b; }   ///< B: Vb + Vg / N_E, same units
    /// The optimum of the point estimates before clamping and before the uncertainty of B
    /// is allowed for, as a ratio N_L* / N_E (0 before any).
    double optimalRatio() const { return m_ratio; }

    /// Bounds of N_L / N_E: at most 16 light paths per camera sample, at least 1 per 64;
    /// one update changes N_L by at most a factor of 2 from the phase's (the estimates are noisy
    /// early on), so one plan block changes it at most that much.
    static constexpr double kMinRatio = 1.0 / 64, kMaxRatio = 16, kMaxStep = 2;
    /// Estimates are running means over about this many of the latest phases.
    static constexpr int kMemory = 8;
    /// The light side's variance B is read off its contributions, pooled over the running
    /// window (about kMemory phases, n of them): a side lit by rare events (light through
    /// specular optics to a small target) is mostly silent with rare huge values. So the
    /// balance trusts B only within B (1 +- kTailFactor / sqrt(n)): it lowers N_L only to the
    /// optimum of the upper bound and raises it only to that of the lower, and with n = 0
    /// leaves it alone. (A hard "fewer than 1000 contributions in a phase: N_L stays" kept
    /// cpim's HUD at N_L = N_E, where a quarter of that reached 5 % 1.3x sooner; pm there,
    /// with 0-2 contributions per phase, had pinned N_L at 16 N_E on one noisy reading.)
    static constexpr double kTailFactor = 3;

    /// Everything update() has learnt, for resuming a run; restore() throws InputError when the
    /// numbers do not fit (another run's camera samples, a wrong count).
    std::vector<double> state() const;
    void restore(const std::vector<double>& state);

  private:
    uint64_t m_cameraSamples, m_next;
    // Running means of the per-sample constants and of the costs (camera side per phase,
    // light side per path).
    int m_phases = 0;
    double m_a = 0, m_b = 0, m_te = 0, m_tl = 0, m_ratio = 0;
    double m_events = 0;  // running mean of the light side's contributions per phase
};

}  // namespace imphoton
