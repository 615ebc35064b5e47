#include "imphoton/study/report.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "imphoton/analysis/contrast.h"
#include "imphoton/analysis/false_color.h"
#include "imphoton/analysis/glare.h"
#include "imphoton/core/error.h"
#include "imphoton/io/analysis_input.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/markup.h"
#include "imphoton/io/png.h"
#include "imphoton/io/svg_plot.h"

namespace imphoton::study {

using io::ExrLuminance;
using io::LogSeries;
using io::Mask;
using io::PlotSeries;

namespace {

std::string esc(const std::string& s) {
    return io::escapeMarkup(s);
}

std::string reportNumber(double v, int p = 4) {
    return formatNumber(v, p);
}

// The glare metrics of a fisheye run, and its glare sources.
void writeGlareTables(std::ostringstream& h, const analysis::GlareResult* glare) {
    h << "<h3>Glare</h3><table><tr><th>Ev "
         "(lx)</th><th>DGP</th><th>UGR</th><th>DGI</th><th>veiling luminance "
         "(cd/m²)</th><th>sources</th></tr><tr><td>"
      << reportNumber(glare->evLx) << "</td><td>" << reportNumber(glare->dgp, 3) << "</td><td>"
      << reportNumber(glare->ugr, 3) << "</td><td>" << reportNumber(glare->dgi, 3) << "</td><td>"
      << reportNumber(glare->veilingLuminanceCdM2) << "</td><td>" << glare->sources.size()
      << "</td></tr></table>\n";
    if (!glare->sources.empty()) {
        h << "<table><tr><th>source</th><th>luminance (cd/m²)</th><th>solid angle "
             "(sr)</th><th>position "
             "index</th><th>direction (x right, y up, z view)</th></tr>";
        for (size_t i = 0; i < glare->sources.size(); ++i) {
            const auto& s = glare->sources[i];
            h << "<tr><td>" << i + 1 << "</td><td>" << reportNumber(s.luminanceCdM2) << "</td><td>"
              << reportNumber(s.solidAngleSr) << "</td><td>" << reportNumber(s.positionIndex, 3)
              << "</td><td>(" << reportNumber(s.direction.x, 3) << ", "
              << reportNumber(s.direction.y, 3) << ", " << reportNumber(s.direction.z, 3)
              << ")</td></tr>";
        }
        h << "</table>\n";
    }
}

// The contrast and visibility of the target against the background masks.
void writeContrastTable(std::ostringstream& h, const ReportOptions& opt, const ExrLuminance& e,
                        const std::string& logPath, const analysis::GlareResult* glare) {
    const Mask t = io::readMask(opt.targetMask), b = io::readMask(opt.backgroundMask);
    if (t.width == e.width && t.height == e.height && b.width == e.width && b.height == e.height) {
        analysis::ContrastInput in =
            io::contrastInput(e, t, b, io::centralPixelAngle(e, logPath, "", 0));
        in.veilingCdM2 = glare ? glare->veilingLuminanceCdM2 : 0;
        if (opt.ageYears) in.ageYears = *opt.ageYears;
        const analysis::ContrastResult c = analysis::analyseContrast(in);
        h << "<h3>Contrast and visibility</h3><table><tr><th>target "
             "(cd/m²)</th><th>background (cd/m²)</th>"
             "<th>Weber</th><th>Michelson</th><th>ratio</th><th>size (arcmin)</th><th>ΔL "
             "threshold (cd/m²)</th>"
             "<th>VL</th><th>visible</th></tr><tr><td>"
          << reportNumber(c.targetCdM2) << "</td><td>" << reportNumber(c.backgroundCdM2)
          << "</td><td>" << reportNumber(c.weber, 3) << "</td><td>" << reportNumber(c.michelson, 3)
          << "</td><td>" << reportNumber(c.ratio, 3) << "</td><td>"
          << reportNumber(c.targetArcmin, 3) << "</td><td>"
          << reportNumber(c.thresholdDeltaLCdM2, 3) << "</td><td>"
          << reportNumber(c.visibilityLevel, 3) << "</td><td>" << (c.visible ? "yes" : "no")
          << "</td></tr></table>\n";
    } else {
        h << "<p>Masks and image differ in size: no contrast table.</p>\n";
    }
}

}  // namespace

std::string makeReport(const ReportOptions& opt) {
    if (opt.logs.empty()) throw InputError("report: give at least one convergence log");
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
      << esc(opt.title)
      << "</"
         "title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-"
         "collapse:collapse;"
         "margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px "
         "8px;text-align:right}th{background:#eee}"
         ".run{margin-bottom:2em}img{image-rendering:pixelated;max-width:100%}</style></"
         "head><body>\n<h1>"
      << esc(opt.title) << "</h1>\n";
    std::vector<PlotSeries> series;
    for (const std::string& logPath : opt.logs) {
        const LogSeries log = io::readConvergenceLog(logPath);
        PlotSeries p;
        p.label = log.method + " (" + std::filesystem::path(log.scene).stem().string() + ")";
        p.x = log.timeS;
        const bool hasRef = std::any_of(log.referenceError.begin(), log.referenceError.end(),
                                        [](double v) { return std::isfinite(v); });
        p.y = hasRef ? log.referenceError : log.estimatedError;
        series.push_back(p);

        h << "<div class=\"run\"><h2>" << esc(std::filesystem::path(log.scene).filename().string())
          << " — " << esc(log.method) << "</h2>\n<p>" << log.timeS.size() << " phases, "
          << reportNumber(log.totalTimeS) << " s, " << esc(log.stopReason)
          << "; final estimated error "
          << (log.estimatedError.empty() ? "–"
                                         : reportNumber(100 * log.estimatedError.back(), 3) + " %")
          << ".</p>\n";
        if (log.output.empty() || !std::filesystem::exists(log.output)) {
            h << "<p>The luminance image named in the log is missing: " << esc(log.output)
              << "</p></div>\n";
            continue;
        }
        const ExrLuminance e = io::readExrLuminance(log.output);
        analysis::LuminanceImage img{e.width, e.height, e.Y};
        const auto proj = e.attrs.strings.find("imphoton:projection");
        const bool fisheye = proj != e.attrs.strings.end() && proj->second != "perspective";
        std::optional<analysis::GlareResult> glare;
        if (fisheye) {
            analysis::GlareOptions g;
            g.projection = proj->second == "equisolid" ? analysis::Projection::Equisolid
                                                       : analysis::Projection::Equidistant;
            const auto fov = e.attrs.numbers.find("imphoton:fov_deg");
            if (fov != e.attrs.numbers.end()) g.fovDeg = fov->second;
            g.thresholdCdM2 = opt.glareThresholdCdM2;
            if (opt.ageYears) g.ageYears = *opt.ageYears;
            glare = analysis::analyseGlare(img, g);
        }
        analysis::FalseColorOptions fc;
        fc.glare = glare ? &*glare : nullptr;
        h << "<img alt=\"false-colour luminance\" src=\"data:image/png;base64,"
          << io::base64(io::encodePng(analysis::falseColorImage(img, fc))) << "\">\n";
        if (glare) writeGlareTables(h, &*glare);
        if (!opt.targetMask.empty() && !opt.backgroundMask.empty())
            writeContrastTable(h, opt, e, log.output, glare ? &*glare : nullptr);
        h << "</div>\n";
    }
    h << "<h2>Error against run time</h2>\n"
      << io::logLogPlotSvg(series, "Error against run time", "wall time (s)", "relative error")
      << "</body></html>\n";
    return h.str();
}

}  // namespace imphoton::study
