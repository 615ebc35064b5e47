#pragma once
// Threshold luminance difference and visibility level after Adrian (1989), "Visibility of
// targets: model for calculation", Lighting Res. Technol. 21(4):181 — the model of
// ANSI/IES RP-8 small-target visibility:
//   dL_th = k (sqrt(Phi) / alpha + sqrt(L))² F_time F_age,
// alpha the target's visual angle (arcmin), L the adaptation (background + veiling)
// luminance, k = 1 for 50 % detection in the laboratory (RP-8: k = 2.6, age 60, t = 0.2 s).
// For targets darker than the background the negative-contrast factor F_cp applies.
// VL = dL_actual / dL_th.

namespace imphoton::analysis {

struct VisibilityParams {
    double targetArcmin = 10;
    double backgroundCdM2 = 1;  ///< adaptation luminance, veiling luminance included
    double ageYears = 23;
    double exposureS = 2;
    double k = 1;
    bool negativeContrast = false;
};

/// dL_th in cd/m². Throws InputError outside the model's domain (alpha or L <= 0, age >= 75).
double thresholdDeltaL(const VisibilityParams& p);

}  // namespace imphoton::analysis
