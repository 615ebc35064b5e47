#include "imphoton/study/study_report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imphoton/analysis/false_color.h"
#include "imphoton/hud/hud_findings.h"
#include "imphoton/io/markup.h"
#include "imphoton/io/png.h"

namespace imphoton::study {

namespace {

using json = nlohmann::json;

json opt(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

std::string summaryNumber(double v, int p = 3) {
    return formatNumber(v, p);
}
std::string summaryNumber(const std::optional<double>& v, int p = 3) {
    return v ? summaryNumber(*v, p) : "–";
}

}  // namespace

std::string studySummaryJson(const Study& study, const std::vector<StudyResult>& results) {
    json list = json::array();
    for (const StudyResult& r : results) {
        const hud::HudMetrics& m = r.metrics;
        list.push_back({
            {"name", r.name},
            {"image", r.image},
            {"false_color", r.falseColor},
            {"fisheye_image", r.fisheyeImage},
            {"method", r.method},
            {"environment", r.environment},
            {"led_luminance_cd_m2", r.ledLuminance},
            {"black_level", r.blackLevel},
            {"background_luminance_cd_m2", m.background.mean},
            {"background_luminance_stderr_cd_m2", m.background.standardError},
            {"symbol_luminance_cd_m2", m.symbol.mean},
            {"symbol_luminance_stderr_cd_m2", m.symbol.standardError},
            {"spot_luminance_cd_m2", m.spot.mean},
            {"spot_luminance_stderr_cd_m2", m.spot.standardError},
            {"symbol_luminance_from_optics_cd_m2", m.symbolPerLed * r.ledLuminance},
            {"spot_luminance_from_optics_cd_m2", m.spotPerLed * r.ledLuminance},
            {"veiling_luminance_cd_m2", m.veilingCdM2},
            {"symbol_contrast_ratio", opt(m.symbolContrastRatio)},
            {"spot_contrast_ratio", opt(m.spotContrastRatio)},
            {"symbol_visibility_level", m.symbolVl},
            {"spot_visibility_level", m.spotVl},
            {"symbol_passes", m.symbolPasses},
            {"spot_noticed", m.spotNoticed},
            {"led_min_for_symbol_cd_m2", opt(m.ledMinForSymbol)},
            {"led_max_for_unnoticed_spot_cd_m2", opt(m.ledMaxForSpot)},
            {"dgp", r.dgp},
            {"eye_illuminance_lx", r.evLx},
            {"eye_illuminance_stderr_lx", r.evStdErrLx},
            {"sun_visible_fraction", r.sunVisibleFraction},
            {"sun_angle_from_view_deg", opt(r.sunAngleFromViewDeg)},
            {"sun_eye_illuminance_lx", r.sunEyeIlluminanceLx},
            {"sun_lcd_illuminance_lx", r.sunLcdIlluminanceLx},
            {"sun_reflex_cd_m2", r.sunReflexCdM2},
            {"sun_reflex_stderr_cd_m2", r.sunReflexStdErrCdM2},
            {"sun_reflex_peak_cd_m2", r.sunReflexPeakCdM2},
            {"render_time_s", r.timeS},
            {"estimated_error", r.estimatedError},
            {"pixels",
             {{"symbol", m.symbol.pixels},
              {"spot", m.spot.pixels},
              {"background", m.background.pixels}}},
        });
    }
    json j = {{"study", study.path},
              {"base_scene", study.basePath},
              {"observer",
               {{"age", study.observer.ageYears},
                {"exposure_s", study.observer.exposureS},
                {"k", study.observer.k}}},
              {"criteria",
               {{"symbol_min_contrast_ratio", study.criteria.symbolMinContrastRatio},
                {"symbol_min_vl", study.criteria.symbolMinVl},
                {"spot_max_vl", study.criteria.spotMaxVl}}},
              {"conditions", list}};
    return j.dump(2) + "\n";
}

std::vector<std::string> studyFindings(const Study& study,
                                       const std::vector<StudyResult>& results) {
    std::vector<std::string> out;
    for (const StudyResult& r : results)
        out.push_back(hud::findingText(r.name, r.metrics, study.criteria));
    return out;
}

std::string studyReportHtml(const Study& study, const std::vector<StudyResult>& results) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>HUD study: "
      << io::escapeMarkup(study.path)
      << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1300px}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px "
         "6px;text-align:right}th{background:#eee}td:first-child{text-align:left}"
         ".grid{display:flex;flex-wrap:wrap;gap:12px}.cond{width:400px}"
         ".cond img{width:100%;image-rendering:pixelated}.bad{color:#b00}.good{color:#060}"
         "</style></head><body>\n";
    h << "<h1>HUD study</h1>\n<p>Study <code>" << io::escapeMarkup(study.path)
      << "</code> on the base scene <code>" << io::escapeMarkup(study.basePath)
      << "</code>. The driver's view through the windshield, false colour in cd/m² (log "
         "scale). Symbol = the LCD's lit pixels seen through the optics; spot = its black "
         "pixels, lit by the backlight through the panel's finite contrast; background = the "
         "world around the spot. Observer: age "
      << summaryNumber(study.observer.ageYears) << ", exposure "
      << summaryNumber(study.observer.exposureS) << " s, k " << summaryNumber(study.observer.k)
      << " (Adrian's visibility model). Criteria: the symbol passes with CR ≥ "
      << summaryNumber(study.criteria.symbolMinContrastRatio) << " and VL ≥ "
      << summaryNumber(study.criteria.symbolMinVl) << "; the spot is noticed with VL ≥ "
      << summaryNumber(study.criteria.spotMaxVl) << ".</p>\n<div class=\"grid\">\n";
    for (const StudyResult& r : results) {
        analysis::FalseColorOptions fc;
        h << "<div class=\"cond\"><h3>" << io::escapeMarkup(r.name) << "</h3>";
        if (!r.view.Y.empty())
            h << "<img alt=\"" << io::escapeMarkup(r.name) << "\" src=\"data:image/png;base64,"
              << io::base64(io::encodePng(analysis::falseColorImage(r.view, fc))) << "\">";
        h << "<p>LED " << summaryNumber(r.ledLuminance) << " cd/m² · symbol "
          << summaryNumber(r.metrics.symbol.mean) << " · spot "
          << summaryNumber(r.metrics.spot.mean) << " · background "
          << summaryNumber(r.metrics.background.mean) << " cd/m²</p></div>\n";
    }
    h << "</div>\n<h2>Numbers</h2>\n<table><tr><th>condition</th><th>LED cd/m²</th>"
         "<th>background cd/m²</th><th>symbol cd/m²</th><th>spot cd/m²</th><th>symbol "
         "CR</th><th>symbol VL</th><th>spot CR</th><th>spot VL</th><th>DGP</th><th>LED "
         "range cd/m²</th><th>render s</th><th>est. error</th></tr>\n";
    for (const StudyResult& r : results) {
        const hud::HudMetrics& m = r.metrics;
        auto withSe = [](const hud::RegionLuminance& x) {
            return summaryNumber(x.mean) + " ± " + summaryNumber(x.standardError, 2);
        };
        h << "<tr><td>" << io::escapeMarkup(r.name) << "</td><td>" << summaryNumber(r.ledLuminance)
          << "</td><td>" << withSe(m.background) << "</td><td>" << withSe(m.symbol) << "</td><td>"
          << withSe(m.spot) << "</td><td>" << summaryNumber(m.symbolContrastRatio)
          << "</td><td class=\"" << (m.symbolPasses ? "good" : "bad") << "\">"
          << summaryNumber(m.symbolVl) << "</td><td>" << summaryNumber(m.spotContrastRatio)
          << "</td><td class=\"" << (m.spotNoticed ? "bad" : "good") << "\">"
          << summaryNumber(m.spotVl) << "</td><td>" << summaryNumber(r.dgp) << "</td><td>"
          << io::escapeMarkup(hud::ledRangeText(m)) << "</td><td>" << summaryNumber(r.timeS)
          << "</td><td>" << summaryNumber(100 * r.estimatedError, 2) << " %</td></tr>\n";
    }
    h << "</table>\n<h2>The sun</h2>\n<p>The solar disc as the eye sees it through the "
         "windshield (added to the fisheye's glare analysis at its true luminance and size), "
         "and its reflex: sunlight the optics bring onto the LCD, reflected by the panel back "
         "into the virtual image.</p>\n<table><tr><th>condition</th><th>disc open</th><th>from "
         "the line of sight</th><th>direct eye illuminance lx</th><th>Ev lx</th><th>veiling "
         "cd/m²</th><th>LCD illuminance lx</th><th>reflex cd/m²</th></tr>\n";
    for (const StudyResult& r : results) {
        h << "<tr><td>" << io::escapeMarkup(r.name) << "</td><td>"
          << summaryNumber(100 * r.sunVisibleFraction, 3) << " %</td><td>"
          << (r.sunAngleFromViewDeg ? summaryNumber(*r.sunAngleFromViewDeg, 3) + "°" : "–")
          << "</td><td>" << summaryNumber(r.sunEyeIlluminanceLx) << "</td><td>"
          << summaryNumber(r.evLx) << " ± " << summaryNumber(r.evStdErrLx, 2) << "</td><td>"
          << summaryNumber(r.metrics.veilingCdM2) << "</td><td>"
          << summaryNumber(r.sunLcdIlluminanceLx) << "</td><td>" << summaryNumber(r.sunReflexCdM2)
          << " ± " << summaryNumber(r.sunReflexStdErrCdM2, 2) << "</td></tr>\n";
    }
    h << "</table>\n<h2>What the study shows</h2>\n<ul>\n";
    for (const std::string& f : studyFindings(study, results))
        h << "<li>" << io::escapeMarkup(f) << "</li>\n";
    h << "</ul>\n<p>The LED range follows from linearity: each region's luminance is "
         "a·L<sub>LED</sub> + b, a from the optics (mirror reflectances × windshield "
         "reflection, per pixel), b what the render shows beyond it (the world, the veiling "
         "reflections, sunlight on the LCD).</p>\n</body></html>\n";
    return h.str();
}

}  // namespace imphoton::study
