#pragma once
// What a HUD study writes beside its images: summary.json (one entry per condition) and one
// HTML page with the false-colour views side by side, the table of luminances, contrasts and
// visibility levels, and what the numbers say.
#include <string>
#include <vector>

#include "imphoton/analysis/glare.h"
#include "imphoton/study/study.h"

namespace imphoton::study {

struct StudyResult {
    std::string name;
    std::string image, falseColor, fisheyeImage;  ///< file names in the output folder
    std::string method, environment;
    double ledLuminance = 0, blackLevel = 0;
    double timeS = 0, estimatedError = 0;
    double dgp = 0, evLx = 0, evStdErrLx = 0;
    /// The solar disc from the eye (sun::SunView): open fraction, the direct eye illuminance
    /// it gives through the windshield, and its centre's angle from the line of sight (none
    /// without a solar position).
    double sunVisibleFraction = 0, sunEyeIlluminanceLx = 0;
    std::optional<double> sunAngleFromViewDeg;
    /// The sun on the LCD through the optics (mean over the panel, lx) and the luminance the
    /// panel's reflection of it adds to the virtual image (mean over the panel, its standard
    /// error, and the brightest 2.5 mm bin), cd/m²: a part of the symbol and spot luminance.
    double sunLcdIlluminanceLx = 0, sunReflexCdM2 = 0, sunReflexStdErrCdM2 = 0,
           sunReflexPeakCdM2 = 0;
    hud::HudMetrics metrics;
    analysis::LuminanceImage view;  ///< for the report's picture
};

std::string studySummaryJson(const Study& study, const std::vector<StudyResult>& results);
/// One sentence per condition: noticed or not, passes or not, the LED range
/// (hud::findingText: the judgement is the metrics', hud/hud_findings.h).
std::vector<std::string> studyFindings(const Study& study, const std::vector<StudyResult>& results);
std::string studyReportHtml(const Study& study, const std::vector<StudyResult>& results);

}  // namespace imphoton::study
