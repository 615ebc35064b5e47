#include "imphoton/study/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "imphoton/core/error.h"
#include "imphoton/core/stopwatch.h"
#include "imphoton/core/student_t.h"
#include "imphoton/render/renderer.h"

namespace imphoton::study {

std::vector<ValidationCase> readValidationCases(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the case list");
    nlohmann::json j;
    try {
        f >> j;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": invalid JSON");
    }
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array())
        throw InputError(path + ": expected an object with a 'cases' array");
    const auto base = std::filesystem::path(path).parent_path();
    std::vector<ValidationCase> out;
    for (size_t i = 0; i < j["cases"].size(); ++i) {
        const auto& c = j["cases"][i];
        const std::string where = path + ": cases[" + std::to_string(i) + "]";
        if (!c.is_object() || !c.contains("case") || !c.contains("scene") ||
            !c.contains("analytic") || !c["analytic"].is_number())
            throw InputError(where + ": needs 'case', 'scene' and a numeric 'analytic'");
        ValidationCase v;
        v.name = c["case"].get<std::string>();
        v.scene = (base / c["scene"].get<std::string>()).lexically_normal().string();
        v.analytic = c["analytic"].get<double>();
        if (c.contains("formula")) v.formula = c["formula"].get<std::string>();
        if (c.contains("region")) {
            const auto& r = c["region"];
            if (!r.is_array() || r.size() != 4)
                throw InputError(where + ".region: must be [x0, x1, y0, y1]");
            v.hasRegion = true;
            v.x0 = r[0].get<int>(), v.x1 = r[1].get<int>(), v.y0 = r[2].get<int>(),
            v.y1 = r[3].get<int>();
        }
        out.push_back(v);
    }
    return out;
}

namespace {
// The mean of the first n values and the sum of their squared deviations from it.
std::pair<double, double> meanAndSquares(const std::vector<double>& v, int n) {
    double mean = 0, ss = 0;
    for (int i = 0; i < n; ++i) mean += v[i] / n;
    for (int i = 0; i < n; ++i) ss += (v[i] - mean) * (v[i] - mean);
    return {mean, ss};
}
}  // namespace

RegionEstimate estimateFromPhases(const PhaseSeries& s, int phases) {
    RegionEstimate e;
    e.phases = std::min<int>(phases, static_cast<int>(s.means.size()));
    if (e.phases <= 0) return e;
    const double p = e.phases;
    const auto [mean, ss] = meanAndSquares(s.means, e.phases);
    e.mean = mean;
    e.stdErr = meanErrorBar(e.phases > 1 ? ss / (p - 1) : 0.0, e.phases, e.mean);
    if (static_cast<int>(s.biases.size()) >= e.phases && e.phases > 1) {
        const auto [b, sb] = meanAndSquares(s.biases, e.phases);
        e.bias = std::sqrt(std::max(0.0, b * b - sb / ((p - 1) * p)));
    }
    return e;
}

double RegionEstimate::error() const {
    return std::hypot(stdErr, bias);
}

bool validationPasses(const RegionEstimate& e, double analytic) {
    const double diff = std::fabs(e.mean - analytic);
    return diff <= 3 * e.error() && e.error() <= kMaxErrorBar * std::fabs(analytic);
}

int phasesWithinBudget(const PhaseSeries& s, double budgetS) {
    for (size_t i = 0; i < s.times.size(); ++i)
        if (timeBudgetReached(s.times[i], static_cast<int>(i + 1), budgetS))
            return static_cast<int>(i + 1);
    return static_cast<int>(s.times.size());
}

std::vector<CoverageRow> coverageRows(const std::vector<CoverageRun>& runs) {
    std::vector<CoverageRow> rows;
    for (const CoverageRun& r : runs) {
        auto it = std::find_if(rows.begin(), rows.end(), [&](const CoverageRow& c) {
            return c.method == r.method && c.timeS == r.timeS;
        });
        if (it == rows.end()) {
            rows.push_back({});
            it = rows.end() - 1;
            it->method = r.method;
            it->timeS = r.timeS;
        }
        const double a = std::fabs(r.z);
        ++it->runs;
        it->within1 += a <= 1;
        it->within2 += a <= 2;
        it->within3 += a <= 3;
        it->beyond4 += !(a <= 4);
        it->failed += !r.pass;
        if (!(a <= std::fabs(it->worstZ))) {
            it->worstZ = r.z;
            it->worstCase = r.caseName;
            it->worstSeed = r.seed;
        }
    }
    std::stable_sort(rows.begin(), rows.end(), [](const CoverageRow& a, const CoverageRow& b) {
        return a.method != b.method ? a.method < b.method : a.timeS < b.timeS;
    });
    return rows;
}

std::string coverageMarkdown(const std::vector<CoverageRow>& rows) {
    std::ostringstream o;
    o << "| method | time (s) | runs | within 1 σ | within 2 σ | within 3 σ | beyond 4 σ | failed "
         "| "
         "worst (z, case, seed) |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    char b[512];
    for (const CoverageRow& r : rows) {
        const double n = std::max(1, r.runs);
        std::snprintf(
            b, sizeof b,
            "| %s | %g | %d | %.1f %% | %.1f %% | %.1f %% | %d | %d | %+.2f, %s, %llu |\n",
            r.method.c_str(), r.timeS, r.runs, 100 * r.within1 / n, 100 * r.within2 / n,
            100 * r.within3 / n, r.beyond4, r.failed, r.worstZ, r.worstCase.c_str(),
            static_cast<unsigned long long>(r.worstSeed));
        o << b;
    }
    return o.str();
}

std::vector<CoverageRun> coverageRuns(const std::vector<CoverageSeries>& series,
                                      const std::vector<double>& times) {
    std::vector<CoverageRun> runs;
    for (const CoverageSeries& c : series)
        for (double t : times) {
            const RegionEstimate e = estimateFromPhases(c.series, phasesWithinBudget(c.series, t));
            CoverageRun r;
            r.caseName = c.caseName;
            r.method = c.method;
            r.seed = c.seed;
            r.timeS = t;
            r.phases = e.phases;
            r.relativeError = (e.mean - c.analytic) / c.analytic;
            r.estimatedError = e.error() / std::fabs(c.analytic);
            r.biasError = e.bias / std::fabs(c.analytic);
            r.z = (e.mean - c.analytic) / e.error();
            r.pass = c.droppedSamples == 0 && validationPasses(e, c.analytic);
            runs.push_back(r);
        }
    return runs;
}

std::vector<CoverageSeries> readCoverageSeries(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the coverage file");
    std::ostringstream text;
    text << f.rdbuf();
    return parseCoverageSeries(text.str(), path);
}

std::vector<CoverageSeries> parseCoverageSeries(const std::string& text, const std::string& path) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {
        throw InputError(path + ": invalid JSON");
    }
    if (!j.is_object() || !j.contains("series") || !j["series"].is_array())
        throw InputError(path +
                         ": expected an object with a 'series' array (imphoton validate "
                         "--coverage --json)");
    std::vector<CoverageSeries> out;
    for (size_t i = 0; i < j["series"].size(); ++i) {
        const auto& e = j["series"][i];
        try {
            CoverageSeries c;
            c.caseName = e.at("case").get<std::string>();
            c.method = e.at("method").get<std::string>();
            c.seed = e.at("seed").get<uint64_t>();
            c.analytic = e.at("analytic").get<double>();
            c.droppedSamples = e.at("dropped_samples").get<uint64_t>();
            c.series.means = e.at("phase_means").get<std::vector<double>>();
            c.series.times = e.at("phase_times").get<std::vector<double>>();
            if (e.contains("phase_biases"))
                c.series.biases = e.at("phase_biases").get<std::vector<double>>();
            if (c.series.means.size() != c.series.times.size() ||
                (!c.series.biases.empty() && c.series.biases.size() != c.series.means.size()))
                throw std::length_error("");
            out.push_back(std::move(c));
        } catch (const std::exception&) {
            throw InputError(path + ": series[" + std::to_string(i) +
                             "]: needs case, method, seed, analytic, dropped_samples and "
                             "phase_means and phase_times (and phase_biases, if any) of one "
                             "length");
        }
    }
    return out;
}

std::string coverageJson(const std::vector<CoverageRow>& rows, const std::vector<CoverageRun>& runs,
                         const std::vector<CoverageSeries>& series) {
    nlohmann::json j;
    j["table"] = nlohmann::json::array();
    for (const CoverageRow& r : rows)
        j["table"].push_back({{"method", r.method},
                              {"time_s", r.timeS},
                              {"runs", r.runs},
                              {"within_1", r.within1},
                              {"within_2", r.within2},
                              {"within_3", r.within3},
                              {"beyond_4", r.beyond4},
                              {"failed", r.failed},
                              {"worst_z", r.worstZ},
                              {"worst_case", r.worstCase},
                              {"worst_seed", r.worstSeed}});
    j["runs"] = nlohmann::json::array();
    for (const CoverageRun& r : runs)
        j["runs"].push_back({{"case", r.caseName},
                             {"method", r.method},
                             {"seed", r.seed},
                             {"time_s", r.timeS},
                             {"phases", r.phases},
                             {"relative_error", r.relativeError},
                             {"estimated_error", r.estimatedError},
                             {"bias_error", r.biasError},
                             {"z", std::isfinite(r.z) ? nlohmann::json(r.z) : nlohmann::json()},
                             {"pass", r.pass}});
    j["series"] = nlohmann::json::array();
    for (const CoverageSeries& c : series) {
        j["series"].push_back({{"case", c.caseName},
                               {"method", c.method},
                               {"seed", c.seed},
                               {"analytic", c.analytic},
                               {"dropped_samples", c.droppedSamples},
                               {"phase_means", c.series.means},
                               {"phase_times", c.series.times}});
        if (!c.series.biases.empty()) j["series"].back()["phase_biases"] = c.series.biases;
    }
    return j.dump(1) + "\n";
}

std::string validationJson(const std::vector<ValidationRow>& rows) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows)
        j.push_back({{"case", r.caseName},
                     {"method", r.method},
                     {"computed", r.computed},
                     {"analytic", r.analytic},
                     {"relative_error", r.relativeError},
                     {"estimated_error", r.estimatedError},
                     {"time_s", r.timeS},
                     {"pass", r.pass}});
    return j.dump(2) + "\n";
}

std::string validationMarkdown(const std::vector<ValidationRow>& rows) {
    std::ostringstream o;
    o << "| case | method | computed | analytic | relative error | estimated error | time (s) | "
         "pass |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    char b[256];
    for (const auto& r : rows) {
        std::snprintf(b, sizeof b, "| %s | %s | %.6g | %.6g | %+.3f %% | %.3f %% | %.2f | %s |\n",
                      r.caseName.c_str(), r.method.c_str(), r.computed, r.analytic,
                      100 * r.relativeError, 100 * r.estimatedError, r.timeS,
                      r.pass ? "yes" : "**no**");
        o << b;
    }
    return o.str();
}

}  // namespace imphoton::study
