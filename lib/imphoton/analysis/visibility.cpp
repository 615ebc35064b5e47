#include "imphoton/analysis/visibility.h"

#include <algorithm>
#include <cmath>

#include "imphoton/core/error.h"

namespace imphoton::analysis {

namespace {

// Ricco–Weber terms of Adrian's fits, by range of the adaptation luminance.
void adrianTerms(double lb, double* sqrtPhi, double* sqrtL) {
    const double lg = std::log10(lb);
    if (lb >= 0.6) {
        *sqrtPhi = std::log10(4.1925 * std::pow(lb, 0.1556)) + 0.1684 * std::pow(lb, 0.5867);
        *sqrtL = 0.05946 * std::pow(lb, 0.466);
    } else if (lb > 0.00418) {
        *sqrtPhi = std::pow(10.0, -0.072 + 0.3372 * lg + 0.0866 * lg * lg);
        *sqrtL = std::pow(10.0, -1.256 + 0.319 * lg);
    } else {
        *sqrtPhi = std::pow(10.0, 0.028 + 0.173 * lg);
        *sqrtL = std::pow(10.0, -0.891 + 0.5275 * lg + 0.0227 * lg * lg);
    }
}

double timeFactor(double alpha, double lb, double t) {
    const double b = std::log10(alpha) + 0.523;
    const double aAlpha = 0.36 - 0.0972 * b * b / (b * b - 2.513 * b + 2.7895);
    const double c = std::log10(lb) + 6.0;
    const double aL = 0.355 - 0.1217 * c * c / (c * c - 10.4 * c + 52.28);
    const double a = std::sqrt(aAlpha * aAlpha + aL * aL) / 2.1;
    return (a + t) / t;
}

double ageFactor(double age) {
    if (age <= 23) return 1.0;
    if (age < 64) return (age - 19) * (age - 19) / 2160.0 + 0.99;
    return (age - 56.6) * (age - 56.6) / 116.3 + 1.43;
}

double positive(double alpha, double lb, double age, double t, double k) {
    double sPhi, sL;
    adrianTerms(lb, &sPhi, &sL);
    const double base = sPhi / alpha + sL;
    return k * base * base * timeFactor(alpha, lb, t) * ageFactor(age);
}

}  // namespace

double thresholdDeltaL(const VisibilityParams& p) {
    if (!(p.targetArcmin > 0)) throw InputError("visibility: target size must be > 0 arcmin");
    if (!(p.backgroundCdM2 > 0))
        throw InputError("visibility: background luminance must be > 0 cd/m²");
    if (!(p.ageYears > 0 && p.ageYears < 75))
        throw InputError("visibility: Adrian's age factor covers ages below 75");
    if (!(p.exposureS > 0)) throw InputError("visibility: exposure time must be > 0 s");
    // Adrian applies the time factor to targets below 60 arcmin only.
    const double t = p.targetArcmin < 60 ? p.exposureS : 1e9;
    const double dl = positive(p.targetArcmin, p.backgroundCdM2, p.ageYears, t, p.k);
    if (!p.negativeContrast) return dl;
    // Negative contrast (Adrian 1989, Lighting Res. Technol. 21(4):181): F_cp = 1 - m alpha^(-beta) / (2.4 dL_pos(t = 2 s)),
    // clamped, as RP-8 implementations do, so that it stays positive.
    const double lb = p.backgroundCdM2, lg = std::log10(lb);
    const double beta = 0.6 * std::pow(lb, -0.1488);
    const double q = lb >= 0.1 ? 0.125 : 0.075;
    const double m = std::pow(10.0, -std::pow(10.0, -(q * (lg + 1) * (lg + 1) + 0.0245)));
    const double pos2 = positive(p.targetArcmin, lb, p.ageYears, 2.0, p.k);
    const double fcp =
        lg <= -2.4
            ? 0.5
            : std::clamp(1.0 - m * std::pow(p.targetArcmin, -beta) / (2.4 * pos2), 0.05, 1.0);
    return dl * fcp;
}

}  // namespace imphoton::analysis
