#include "imphoton/study/condition_result.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "imphoton/core/digest.h"
#include "imphoton/core/error.h"
#include "imphoton/io/text_file.h"

namespace imphoton::study {

namespace {

using nlohmann::json;

json optionalJson(const std::optional<double>& v) {
    return v ? json(*v) : json();
}
std::optional<double> optionalValue(const json& j) {
    if (j.is_null()) return std::nullopt;
    return j.get<double>();
}

json regionJson(const hud::RegionLuminance& r) {
    return {{"mean", r.mean}, {"standard_error", r.standardError}, {"pixels", r.pixels}};
}
hud::RegionLuminance regionValue(const json& j) {
    hud::RegionLuminance r;
    r.mean = j.at("mean").get<double>();
    r.standardError = j.at("standard_error").get<double>();
    r.pixels = j.at("pixels").get<int>();
    return r;
}

}  // namespace

std::string conditionIdentity(const Study& st, const StudyCondition& c, const StudyRunOptions& o) {
    const RenderOverrides& r = o.render;
    return "study " + st.digest + ", scene " + textDigest(c.sceneText) + ", time " +
           std::to_string(o.timeS) + ", method '" + r.method + "', seed " + std::to_string(r.seed) +
           ", samples per phase " + std::to_string(r.samplesPerPhase) + ", light paths " +
           std::to_string(r.lightPaths) +
           (o.phases > 0 ? ", phases " + std::to_string(o.phases) : "");
}

std::string conditionResultText(const std::string& identity, const StudyResult& s) {
    const hud::HudMetrics& m = s.metrics;
    const json j = {{"identity", identity},
                    {"name", s.name},
                    {"image", s.image},
                    {"false_color", s.falseColor},
                    {"fisheye_image", s.fisheyeImage},
                    {"method", s.method},
                    {"environment", s.environment},
                    {"led_luminance", s.ledLuminance},
                    {"black_level", s.blackLevel},
                    {"time_s", s.timeS},
                    {"estimated_error", s.estimatedError},
                    {"dgp", s.dgp},
                    {"ev_lx", s.evLx},
                    {"ev_stderr_lx", s.evStdErrLx},
                    {"sun_visible_fraction", s.sunVisibleFraction},
                    {"sun_eye_illuminance_lx", s.sunEyeIlluminanceLx},
                    {"sun_angle_from_view_deg", optionalJson(s.sunAngleFromViewDeg)},
                    {"sun_lcd_illuminance_lx", s.sunLcdIlluminanceLx},
                    {"sun_reflex_cd_m2", s.sunReflexCdM2},
                    {"sun_reflex_stderr_cd_m2", s.sunReflexStdErrCdM2},
                    {"sun_reflex_peak_cd_m2", s.sunReflexPeakCdM2},
                    {"metrics",
                     {{"symbol", regionJson(m.symbol)},
                      {"spot", regionJson(m.spot)},
                      {"background", regionJson(m.background)},
                      {"veiling_cd_m2", m.veilingCdM2},
                      {"symbol_contrast_ratio", optionalJson(m.symbolContrastRatio)},
                      {"spot_contrast_ratio", optionalJson(m.spotContrastRatio)},
                      {"symbol_vl", m.symbolVl},
                      {"spot_vl", m.spotVl},
                      {"symbol_passes", m.symbolPasses},
                      {"spot_noticed", m.spotNoticed},
                      {"symbol_per_led", m.symbolPerLed},
                      {"spot_per_led", m.spotPerLed},
                      {"led_min_for_symbol", optionalJson(m.ledMinForSymbol)},
                      {"led_max_for_spot", optionalJson(m.ledMaxForSpot)}}}};
    // dump() writes doubles so that they read back to the same value.
    return j.dump(1) + "\n";
}

void writeConditionResult(const std::string& path, const std::string& identity,
                          const StudyResult& s) {
    io::writeTextFileAtomically(path, conditionResultText(identity, s), "condition result");
}

std::optional<StudyResult> readConditionResult(const std::string& path,
                                               const std::string& identity) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    return parseConditionResult(io::readTextFile(path, "condition result"), path, identity);
}

std::optional<StudyResult> parseConditionResult(const std::string& text, const std::string& path,
                                                const std::string& identity) {
    json j;
    try {
        j = json::parse(text);
        if (j.at("identity").get<std::string>() != identity) return std::nullopt;
        StudyResult s;
        s.name = j.at("name").get<std::string>();
        s.image = j.at("image").get<std::string>();
        s.falseColor = j.at("false_color").get<std::string>();
        s.fisheyeImage = j.at("fisheye_image").get<std::string>();
        s.method = j.at("method").get<std::string>();
        s.environment = j.at("environment").get<std::string>();
        s.ledLuminance = j.at("led_luminance").get<double>();
        s.blackLevel = j.at("black_level").get<double>();
        s.timeS = j.at("time_s").get<double>();
        s.estimatedError = j.at("estimated_error").get<double>();
        s.dgp = j.at("dgp").get<double>();
        s.evLx = j.at("ev_lx").get<double>();
        s.evStdErrLx = j.at("ev_stderr_lx").get<double>();
        s.sunVisibleFraction = j.at("sun_visible_fraction").get<double>();
        s.sunEyeIlluminanceLx = j.at("sun_eye_illuminance_lx").get<double>();
        s.sunAngleFromViewDeg = optionalValue(j.at("sun_angle_from_view_deg"));
        s.sunLcdIlluminanceLx = j.at("sun_lcd_illuminance_lx").get<double>();
        s.sunReflexCdM2 = j.at("sun_reflex_cd_m2").get<double>();
        s.sunReflexStdErrCdM2 = j.at("sun_reflex_stderr_cd_m2").get<double>();
        s.sunReflexPeakCdM2 = j.at("sun_reflex_peak_cd_m2").get<double>();
        const json& m = j.at("metrics");
        hud::HudMetrics& h = s.metrics;
        h.symbol = regionValue(m.at("symbol"));
        h.spot = regionValue(m.at("spot"));
        h.background = regionValue(m.at("background"));
        h.veilingCdM2 = m.at("veiling_cd_m2").get<double>();
        h.symbolContrastRatio = optionalValue(m.at("symbol_contrast_ratio"));
        h.spotContrastRatio = optionalValue(m.at("spot_contrast_ratio"));
        h.symbolVl = m.at("symbol_vl").get<double>();
        h.spotVl = m.at("spot_vl").get<double>();
        h.symbolPasses = m.at("symbol_passes").get<bool>();
        h.spotNoticed = m.at("spot_noticed").get<bool>();
        h.symbolPerLed = m.at("symbol_per_led").get<double>();
        h.spotPerLed = m.at("spot_per_led").get<double>();
        h.ledMinForSymbol = optionalValue(m.at("led_min_for_symbol"));
        h.ledMaxForSpot = optionalValue(m.at("led_max_for_spot"));
        return s;
    } catch (const json::exception& e) {
        throw InputError(path + ": a damaged condition result (" + e.what() +
                         "); delete it to render the condition again");
    }
}

}  // namespace imphoton::study
