#include "imphoton/io/convergence_log.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <variant>

#include "imphoton/core/error.h"
#include "imphoton/io/text_file.h"
#include "imphoton/render/method_registry.h"

namespace imphoton::io {

namespace {
nlohmann::json finiteOrNull(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

std::string convergenceLogJson(const RenderResult& r, const RenderSettings& s,
                               const LogContext& ctx) {
    using nlohmann::json;
    json j;
    j["method"] = r.method;
    j["scene"] = ctx.scenePath;
    j["output"] = ctx.outputPath;
    j["width"] = ctx.width;
    j["height"] = ctx.height;
    j["triangles"] = ctx.triangles;
    j["lights"] = ctx.lights;
    if (!ctx.luminaires.empty()) j["luminaires"] = ctx.luminaires;
    j["settings"] = {
        {"method", s.method}, {"time_s", s.timeS},    {"target_error", s.targetError},
        {"spp", s.spp},       {"phases", s.phases},   {"samples_per_phase", s.samplesPerPhase},
        {"seed", s.seed},     {"threads", s.threads}, {"max_depth", s.maxDepth}};
    // Processes that shared the phases (mpirun); each ran `threads` threads.
    j["ranks"] = s.team ? s.team->size() : 1;
    if (s.team) j["bytes_between_ranks"] = r.bytesBetweenRanks;
    json passes = json::array();
    for (const PassInfo& p : r.passes)
        passes.push_back({{"name", p.name}, {"ran", p.ran}, {"reason", p.reason}});
    j["passes"] = passes;
    j["method_reason"] = r.methodReason;
    j["polarization"] = r.polarization.empty() ? "off (scalar transport)" : "on: " + r.polarization;
    j["stop_reason"] = r.stopReason;
    j["total_time_s"] = r.totalTimeS;
    j["dropped_samples"] = r.droppedSamples;
    j["truncated_paths"] = r.truncatedPaths;
    j["warnings"] = r.warnings;
    j["error_kind"] =
        "relative RMS error over light-carrying pixels: noise (error bars) and, for the photon "
        "methods, density-estimation bias; estimated_error^2 = noise_error^2 + bias_error^2";
    const Method* method = findMethod(r.method);
    json phases = json::array();
    for (const PhaseRecord& p : r.phases) {
        json ph = {{"phase", p.phase},
                   {"time_s", p.timeS},
                   {"phase_time_s", p.phaseTimeS},
                   {"estimated_error", finiteOrNull(p.estimatedError)},
                   {"noise_error", finiteOrNull(p.noiseError)},
                   {"bias_error", finiteOrNull(p.biasError)},
                   {"reference_error", finiteOrNull(p.referenceError)},
                   {"reference_relmse", finiteOrNull(p.referenceRelMse)},
                   {"reference_region_error", finiteOrNull(p.referenceRegionError)},
                   {"reference_relmse_excess", finiteOrNull(p.referenceRelMseExcess)},
                   {"fraction_above_target", p.fractionAboveTarget},
                   {"samples_per_pixel", p.samplesPerPixel},
                   {"paths", p.stats.paths},
                   {"rays", p.stats.rays},
                   {"dropped_samples", p.stats.droppedSamples},
                   {"truncated_paths", p.stats.truncatedPaths}};
        // The method's own statistics; "steps.x" goes into the phase's "steps" object.
        if (method)
            for (const PhaseStat& st : method->phaseStats(p.stats, p.phaseTimeS)) {
                const auto dot = st.key.find('.');
                json& into = dot == std::string::npos ? ph : ph[st.key.substr(0, dot)];
                const std::string key = dot == std::string::npos ? st.key : st.key.substr(dot + 1);
                std::visit([&](const auto& v) { into[key] = v; }, st.value);
            }
        phases.push_back(std::move(ph));
        if (std::isfinite(p.cameraVariance))
            phases.back()["light_balance"] = {{"camera_variance", p.cameraVariance},
                                              {"light_variance", p.lightVariance},
                                              {"optimal_ratio", finiteOrNull(p.optimalLightRatio)},
                                              {"camera_cost", p.stats.cameraCost},
                                              {"light_cost", p.stats.lightCost},
                                              {"light_events", p.stats.lightEvents}};
    }
    j["phases"] = phases;
    return j.dump(2);
}

void writeConvergenceLog(const std::string& path, const RenderResult& r, const RenderSettings& s,
                         const LogContext& ctx) {
    writeTextFileAtomically(path, convergenceLogJson(r, s, ctx) + "\n", "convergence log");
}

LogSeries readConvergenceLog(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the convergence log");
    nlohmann::json j;
    try {
        f >> j;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": not valid JSON");
    }
    if (!j.is_object() || !j.contains("phases") || !j["phases"].is_array() || !j.contains("method"))
        throw InputError(path + ": not an imphoton convergence log (no 'method' and 'phases')");
    LogSeries s;
    s.method = j["method"].get<std::string>();
    if (j.contains("scene") && j["scene"].is_string()) s.scene = j["scene"].get<std::string>();
    if (j.contains("output") && j["output"].is_string()) s.output = j["output"].get<std::string>();
    if (j.contains("stop_reason") && j["stop_reason"].is_string())
        s.stopReason = j["stop_reason"].get<std::string>();
    if (j.contains("total_time_s") && j["total_time_s"].is_number())
        s.totalTimeS = j["total_time_s"].get<double>();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto num = [&](const nlohmann::json& p, const char* k) {
        return p.contains(k) && p[k].is_number() ? p[k].get<double>() : nan;
    };
    for (const auto& p : j["phases"]) {
        s.timeS.push_back(num(p, "time_s"));
        s.estimatedError.push_back(num(p, "estimated_error"));
        s.referenceError.push_back(num(p, "reference_error"));
    }
    return s;
}

}  // namespace imphoton::io
