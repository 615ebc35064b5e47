// imphoton validate: the analytic cases of data/validation rendered with each method and
// compared with their closed forms; a table of computed against analytic values.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/render/method_registry.h"
#include "imphoton/render/renderer.h"
#include "imphoton/study/validation.h"
#include "mpi_session.h"

namespace imphoton::cli {

namespace {

struct ValidateOptions {
    std::string cases = IMPHOTON_VALIDATION_CASES;
    std::vector<std::string> methods = methodNames(false);
    std::vector<std::string> only;
    double timeS = 5;
    uint64_t seed = 1;
    bool coverage = false;
    int seeds = 5;
    std::vector<double> times{1, 2, 5, 20};
    std::vector<std::string> rescore;
    int threads = 0;
    std::string markdown, json;
};

struct CaseRun {
    study::PhaseSeries series;
    std::string method;
    uint64_t droppedSamples = 0;
};

// One render of a case, keeping the region's mean of every phase.
CaseRun renderCase(const study::ValidationCase& c, const std::string& method, double timeS,
                   uint64_t seed, int threads) {
    scenefile::SceneFile sf = scenefile::loadSceneFile(c.scene, meshLoader());
    auto scene = Scene::build(sf.scene);
    RenderSettings s = sf.render;
    s.method = method;
    s.timeS = timeS;
    s.seed = seed;
    s.threads = threads;
    s.targetError = 0;
    s.phases = 0;
    s.spp = 0;
    const Camera& cam = scene->camera();
    int x0 = 0, x1 = cam.width(), y0 = 0, y1 = cam.height();
    if (c.hasRegion) x0 = c.x0, x1 = c.x1, y0 = c.y0, y1 = c.y1;
    if (x0 < 0 || y0 < 0 || x1 > cam.width() || y1 > cam.height() || x0 >= x1 || y0 >= y1)
        throw InputError(c.scene + ": the case's region lies outside the image");
    CaseRun out;
    double last = 0, lastBias = 0;
    const RenderResult r =
        render(*scene, s, nullptr, [&](const RenderResult& rr, const RenderSettings&) {
            double sum = 0, bias = 0;
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) {
                    sum += rr.film.meanY(static_cast<size_t>(y) * cam.width() + x);
                    bias += rr.film.meanBiasY(static_cast<size_t>(y) * cam.width() + x);
                }
            const double area = (x1 - x0) * (y1 - y0);
            const double cumulative = sum / area, cumulativeBias = bias / area;
            // The phase's own value from the running means after it and before it.
            const int p = rr.film.phases();
            auto own = [p](double after, double before) { return p * after - (p - 1) * before; };
            out.series.means.push_back(own(cumulative, last));
            out.series.times.push_back(rr.phases.back().timeS);
            if (rr.film.hasBias()) out.series.biases.push_back(own(cumulativeBias, lastBias));
            last = cumulative;
            lastBias = cumulativeBias;
        });
    out.method = r.method;
    out.droppedSamples = r.droppedSamples;
    return out;
}

bool selected(const ValidateOptions& o, const study::ValidationCase& c) {
    if (o.only.empty()) return true;
    for (const std::string& s : o.only)
        if (c.name.find(s) != std::string::npos) return true;
    return false;
}

// A row as JSON, to travel between MPI ranks.
nlohmann::json rowJson(const study::ValidationRow& r) {
    return {{"case", r.caseName},
            {"method", r.method},
            {"computed", r.computed},
            {"analytic", r.analytic},
            {"relative", r.relativeError},
            {"estimated", r.estimatedError},
            {"time", r.timeS},
            {"pass", r.pass}};
}
study::ValidationRow rowFromJson(const nlohmann::json& j) {
    study::ValidationRow r;
    r.caseName = j.at("case").get<std::string>();
    r.method = j.at("method").get<std::string>();
    r.computed = j.at("computed").get<double>();
    r.analytic = j.at("analytic").get<double>();
    r.relativeError = j.at("relative").get<double>();
    r.estimatedError = j.at("estimated").get<double>();
    r.timeS = j.at("time").get<double>();
    r.pass = j.at("pass").get<bool>();
    return r;
}

int runTable(const ValidateOptions& o) {
    const auto cases = study::readValidationCases(o.cases);
    // Under MPI the case-method pairs are dealt round-robin to the ranks (each renders for the
    // same --time, so the shares are even); rank 0 puts the rows back in the list's order.
    const MpiSession& mpi = MpiSession::current();
    std::vector<study::ValidationRow> rows;
    nlohmann::json mine = nlohmann::json::array();
    size_t job = 0;
    for (const auto& c : cases) {
        if (!selected(o, c)) continue;
        for (const std::string& m : o.methods) {
            if (static_cast<int>(job++ % static_cast<size_t>(mpi.size())) != mpi.rank()) continue;
            const CaseRun run = renderCase(c, m, o.timeS, o.seed, o.threads);
            const auto e = study::estimateFromPhases(run.series, run.series.means.size());
            study::ValidationRow r;
            r.caseName = c.name;
            r.method = run.method;
            r.computed = e.mean;
            r.analytic = c.analytic;
            r.relativeError = (e.mean - c.analytic) / c.analytic;
            r.estimatedError = e.error() / std::fabs(c.analytic);
            r.timeS = run.series.times.empty() ? 0 : run.series.times.back();
            r.pass = run.droppedSamples == 0 && study::validationPasses(e, c.analytic);
            rows.push_back(r);
            mine.push_back({{"job", job - 1}, {"row", rowJson(r)}});
            std::fprintf(stderr, "%-50s %-5s %s (%+.3f %%)\n", c.name.c_str(), m.c_str(),
                         r.pass ? "pass" : "FAIL", 100 * r.relativeError);
        }
    }
    if (mpi.distributed()) {
        const std::vector<std::string> all = mpi.gather(mine.dump());
        if (mpi.rank() != 0) return 0;  // rank 0 prints and writes the table
        std::vector<std::pair<size_t, study::ValidationRow>> byJob;
        for (const std::string& text : all)
            for (const auto& e : nlohmann::json::parse(text))
                byJob.emplace_back(e.at("job").get<size_t>(), rowFromJson(e.at("row")));
        std::sort(byJob.begin(), byJob.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        rows.clear();
        for (auto& [k, r] : byJob) rows.push_back(std::move(r));
    }
    const std::string md = study::validationMarkdown(rows);
    std::fputs(md.c_str(), stdout);
    if (!o.markdown.empty()) std::ofstream(o.markdown) << md;
    if (!o.json.empty()) std::ofstream(o.json) << study::validationJson(rows);
    int failed = 0;
    for (const auto& r : rows) failed += !r.pass;
    std::printf("%zu passed, %d failed\n", rows.size() - failed, failed);
    return failed ? 1 : 0;
}

int reportCoverage(const ValidateOptions& o, const std::vector<study::CoverageSeries>& series,
                   const std::vector<double>& times) {
    const auto runs = study::coverageRuns(series, times);
    const auto rows = study::coverageRows(runs);
    const std::string md = study::coverageMarkdown(rows);
    std::fputs(md.c_str(), stdout);
    if (!o.markdown.empty()) std::ofstream(o.markdown) << md;
    if (!o.json.empty()) std::ofstream(o.json) << study::coverageJson(rows, runs, series);
    int short2 = 0, beyond4 = 0;
    for (const auto& r : rows) {
        short2 += r.within2 < 0.9 * r.runs;
        beyond4 += r.beyond4;
    }
    std::printf(
        "%d of %zu method-time rows below 90 %% within 2 estimated errors; %d runs beyond "
        "4\n",
        short2, rows.size(), beyond4);
    return short2 || beyond4 ? 1 : 0;
}

// Every case, method and seed rendered once for the longest time; the shorter budgets are
// read off the same run (the phases a run of that budget would have rendered).
int runCoverage(const ValidateOptions& o) {
    const MpiSession& mpi = MpiSession::current();
    std::vector<double> times = o.times;
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::vector<study::CoverageSeries> series;
    const auto cases = study::readValidationCases(o.cases);
    if (!o.rescore.empty()) {
        if (mpi.rank() != 0) return 0;  // nothing to render: rank 0 scores alone
        // Scored against the case list's closed forms as they are now.
        for (const std::string& f : o.rescore)
            for (auto& c : study::readCoverageSeries(f)) {
                for (const auto& k : cases)
                    if (k.name == c.caseName) c.analytic = k.analytic;
                const bool method =
                    std::find(o.methods.begin(), o.methods.end(), c.method) != o.methods.end();
                if (method && selected(o, {c.caseName, "", "", 0})) series.push_back(std::move(c));
            }
        return reportCoverage(o, series, times);
    }
    size_t total = 0, done = 0, job = 0;
    auto lastWrite = std::chrono::steady_clock::now();
    for (const auto& c : cases) total += selected(o, c) ? o.methods.size() * o.seeds : 0;
    // Under MPI the renders are dealt round-robin to the ranks, as validate's table is.
    if (mpi.distributed()) total = (total + mpi.size() - 1 - mpi.rank()) / mpi.size();
    for (const auto& c : cases) {
        if (!selected(o, c)) continue;
        for (const std::string& m : o.methods)
            for (uint64_t seed = o.seed; seed < o.seed + o.seeds; ++seed) {
                if (static_cast<int>(job++ % static_cast<size_t>(mpi.size())) != mpi.rank())
                    continue;
                const CaseRun run = renderCase(c, m, times.back(), seed, o.threads);
                series.push_back(
                    {c.name, run.method, seed, c.analytic, run.droppedSamples, run.series});
                std::string line;
                for (const auto& r : study::coverageRuns({series.back()}, times)) {
                    char b[64];
                    std::snprintf(b, sizeof b, " %gs %+.2f", r.timeS, r.z);
                    line += b;
                }
                std::fprintf(stderr, "[%zu/%zu] %-46s %-5s seed %llu: z%s\n", ++done, total,
                             c.name.c_str(), m.c_str(), static_cast<unsigned long long>(seed),
                             line.c_str());
                // Written as it goes (every half minute: the phase means make it large), so
                // that an interrupted measurement keeps its renders.
                const auto now = std::chrono::steady_clock::now();
                if (!o.json.empty() && !mpi.distributed() &&
                    now - lastWrite > std::chrono::seconds(30)) {
                    lastWrite = now;
                    const auto runs = study::coverageRuns(series, times);
                    std::ofstream(o.json)
                        << study::coverageJson(study::coverageRows(runs), runs, series);
                }
            }
    }
    if (mpi.distributed()) {
        const std::vector<std::string> all = mpi.gather(study::coverageJson({}, {}, series));
        if (mpi.rank() != 0) return 0;  // rank 0 reports
        // Back in the order one process renders them: case list, methods, seeds.
        const auto key = [&](const study::CoverageSeries& s) {
            size_t ci = 0, mi = 0;
            while (ci < cases.size() && cases[ci].name != s.caseName) ++ci;
            while (mi < o.methods.size() && o.methods[mi] != s.method) ++mi;
            return std::tuple(ci, mi, s.seed);
        };
        series.clear();
        for (size_t r = 0; r < all.size(); ++r)
            for (auto& s : study::parseCoverageSeries(all[r], "rank " + std::to_string(r)))
                series.push_back(std::move(s));
        std::sort(series.begin(), series.end(),
                  [&](const auto& a, const auto& b) { return key(a) < key(b); });
    }
    return reportCoverage(o, series, times);
}

}  // namespace

Runner addValidateCommand(CLI::App& app) {
    auto o = std::make_shared<ValidateOptions>();
    CLI::App* c = app.add_subcommand(
        "validate",
        "Render the analytic validation cases (data/validation/cases.json) with each method and\n"
        "compare them with their closed forms. A case passes when the closed form lies within 3\n"
        "estimated errors of the result (its error bar and, for pm and cpim, its estimated\n"
        "density-estimation bias, in quadrature) and that error is at most 5 % of it. Prints a\n"
        "table; exits with 1 if any case fails.");
    c->add_option("--cases", o->cases,
                  "Case list (default: the repository's data/validation/cases.json)")
        ->check(CLI::ExistingFile);
    c->add_option("--method", o->methods,
                  "Methods to run, repeatable: " + methodNameList() + " (default: every method)")
        ->check(CLI::IsMember(methodChoices()));
    c->add_option("--case", o->only, "Only cases whose name contains this text (repeatable)");
    CLI::Option* time =
        c->add_option("--time", o->timeS, "Render time per case and method in seconds (default 5)")
            ->check(positive());
    c->add_option("-o,--output", o->markdown, "Also write the table as Markdown");
    c->add_option("--json", o->json, "Also write the rows as JSON");
    c->add_option("--seed", o->seed,
                  "Random seed of the renders (default 1); with --coverage the first of --seeds");
    c->add_option("--threads", o->threads, "Worker threads per render (default: all cores)")
        ->check(CLI::PositiveNumber);
    CLI::Option* coverage = c->add_flag(
        "--coverage", o->coverage,
        "Measure how often the estimated error covers the true one: every case and "
        "method\nwith seeds 1..N, each read off at every time of --times; a table per "
        "method and\ntime of the share of runs within 1, 2 and 3 estimated errors. Exits "
        "with 1 if a\nrow has fewer than 90 % within 2 or any run lies beyond 4.");
    c->add_option("--seeds", o->seeds, "With --coverage: seeds per case and method (default 5)")
        ->check(CLI::Range(1, 1000))
        ->needs(coverage);
    c->add_option("--times", o->times,
                  "With --coverage: time budgets in seconds, comma-separated (default 1,2,5,20)")
        ->delimiter(',')
        ->check(positive())
        ->needs(coverage);
    c->add_option("--rescore", o->rescore,
                  "With --coverage: score the renders kept in these --json files of earlier "
                  "measurements (comma-separated) instead of rendering again")
        ->delimiter(',')
        ->check(CLI::ExistingFile)
        ->needs(coverage);
    time->excludes(coverage);
    return [o] { return o->coverage ? runCoverage(*o) : runTable(*o); };
}

}  // namespace imphoton::cli
