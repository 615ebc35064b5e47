#pragma once
// Student's t distribution, for error bars drawn from few phase means: the mean of P phase
// values has (mean - truth) / (s / sqrt(P)) distributed as t with P - 1 degrees of freedom
// when the phases are normal, so an interval of 2 standard errors holds the truth less often
// than the normal's 95.4 % until P is large (70 % at P = 2, 86 % at P = 4).

namespace imphoton {

/// P(T <= t) for T ~ Student's t with `dof` >= 1 degrees of freedom: the closed forms for
/// integer degrees of freedom (Abramowitz & Stegun 26.7.3 and 26.7.4) up to 200, the
/// Cornish-Fisher expansion about the normal beyond.
double studentTCdf(double t, int dof);

/// The q-quantile (0 < q < 1) of Student's t with `dof` >= 1 degrees of freedom.
double studentTQuantile(double q, int dof);

/// The factor that turns the standard error of a mean of `phases` >= 2 values into an error
/// bar that two of it hold the truth as often as two normal standard deviations (95.45 %):
/// t_{P-1}(Phi(2)) / 2 — 6.98 at 2 phases, 1.65 at 4, 1.15 at 10, 1.04 at 30, -> 1.
double errorBarFactor(int phases);

/// Phase images hold float pixels, so a mean carries rounding of up to about one float unit
/// whatever its scatter: an error bar never falls below this share of the mean.
inline constexpr double kFloatResolution = 1.1920928955078125e-07;  // 2^-23

/// The error bar of a mean of `phases` values whose sample variance (over phases, with the
/// P - 1 divisor) is `sampleVariance`: the standard error sqrt(s^2 / P) times
/// errorBarFactor(P), combined in quadrature with the float floor kFloatResolution |mean|.
/// +inf below 2 phases.
double meanErrorBar(double sampleVariance, int phases, double mean);

}  // namespace imphoton
