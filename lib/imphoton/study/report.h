#pragma once
// The HTML report: one self-contained page (images inline) per set of runs, with the
// false-colour image of each run, its glare metrics and sources (fisheye images), the
// contrast and visibility of a target (with masks), and error against run time.
#include <optional>
#include <string>
#include <vector>

namespace imphoton::study {

struct ReportOptions {
    std::vector<std::string> logs;  ///< convergence logs of 'imphoton render' (they name their EXR)
    std::string targetMask, backgroundMask;  ///< optional, for the contrast table
    double glareThresholdCdM2 = 2000;
    /// The observer's age; unset: each analysis's own reference observer (25 years for the
    /// glare's veiling luminance, 23 for visibility: analysis/glare.h, analysis/visibility.h),
    /// as the glare and contrast commands use them.
    std::optional<double> ageYears;
    std::string title = "imphoton report";
};

/// The page's HTML. Throws InputError naming the file at fault.
std::string makeReport(const ReportOptions& opt);

}  // namespace imphoton::study
