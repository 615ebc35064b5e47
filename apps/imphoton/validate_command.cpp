// imphoton validate: the analytic cases of data/validation rendered with each method and
// compared with their closed forms; a table of computed against analytic values.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/integrators/method_registry.h"
#include "imphoton/render/renderer.h"
#include "imphoton/study/validation.h"

namespace imphoton::cli {

namespace {

struct ValidateOptions {
    std::string cases = IMPHOTON_VALIDATION_CASES;
    std::vector<std::string> methods = methodNames(false);
    std::vector<std::string> only;
    double timeS = 5;
    std::string markdown, json;
};

study::ValidationRow runCase(const study::ValidationCase& c, const std::string& method,
                             double timeS) {
    scenefile::SceneFile sf = scenefile::loadSceneFile(c.scene, meshLoader());
    auto scene = Scene::build(sf.scene);
    RenderSettings s = sf.render;
    s.method = method;
    s.timeS = timeS;
    s.targetError = 0;
    s.phases = 0;
    s.spp = 0;
    // The region's error from the scatter of its per-phase means: pixels of one phase are
    // correlated in the photon methods (shared light paths), so per-pixel errors would not do.
    const Camera& cam = scene->camera();
    int x0 = 0, x1 = cam.width(), y0 = 0, y1 = cam.height();
    if (c.hasRegion) x0 = c.x0, x1 = c.x1, y0 = c.y0, y1 = c.y1;
    if (x0 < 0 || y0 < 0 || x1 > cam.width() || y1 > cam.height() || x0 >= x1 || y0 >= y1)
        throw InputError(c.scene + ": the case's region lies outside the image");
    std::vector<double> perPhase;
    double last = 0;
    const RenderResult r =
        render(*scene, s, nullptr, [&](const RenderResult& rr, const RenderSettings&) {
            double sum = 0;
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    sum += rr.film.meanY(static_cast<size_t>(y) * cam.width() + x);
            const double cumulative = sum / ((x1 - x0) * (y1 - y0));
            const int p = rr.film.phases();
            perPhase.push_back(p * cumulative - (p - 1) * last);
            last = cumulative;
        });
    const double p = static_cast<double>(perPhase.size());
    double mean = 0, ss = 0;
    for (double v : perPhase) mean += v / p;
    for (double v : perPhase) ss += (v - mean) * (v - mean);
    const double se = p > 1 ? std::sqrt(ss / (p - 1) / p) : std::numeric_limits<double>::infinity();
    study::ValidationRow row;
    row.caseName = c.name;
    row.method = r.method;
    row.computed = mean;
    row.analytic = c.analytic;
    row.relativeError = (row.computed - c.analytic) / c.analytic;
    row.estimatedError = se / std::fabs(c.analytic);
    row.timeS = r.totalTimeS;
    const double diff = std::fabs(row.computed - c.analytic);
    row.pass = r.droppedSamples == 0 && diff <= 3 * se + 1e-4 * std::fabs(c.analytic) &&
               diff <= 0.02 * std::fabs(c.analytic);
    return row;
}

int run(const ValidateOptions& o) {
    const auto cases = study::readValidationCases(o.cases);
    std::vector<study::ValidationRow> rows;
    for (const auto& c : cases) {
        bool selected = o.only.empty();
        for (const std::string& s : o.only) selected |= c.name.find(s) != std::string::npos;
        if (!selected) continue;
        for (const std::string& m : o.methods) {
            rows.push_back(runCase(c, m, o.timeS));
            const auto& r = rows.back();
            std::fprintf(stderr, "%-50s %-5s %s (%+.3f %%)\n", c.name.c_str(), m.c_str(),
                         r.pass ? "pass" : "FAIL", 100 * r.relativeError);
        }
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

}  // namespace

Runner addValidateCommand(CLI::App& app) {
    auto o = std::make_shared<ValidateOptions>();
    CLI::App* c = app.add_subcommand(
        "validate",
        "Render the analytic validation cases (data/validation/cases.json) with each method and\n"
        "compare them with their closed forms. A case passes within 3 estimated standard errors "
        "and\n"
        "2 %. Prints a table; exits with 1 if any case fails.");
    c->add_option("--cases", o->cases,
                  "Case list (default: the repository's data/validation/cases.json)")
        ->check(CLI::ExistingFile);
    c->add_option("--method", o->methods,
                  "Methods to run, repeatable: " + methodNameList() + " (default: every method)")
        ->check(CLI::IsMember(methodChoices()));
    c->add_option("--case", o->only, "Only cases whose name contains this text (repeatable)");
    c->add_option("--time", o->timeS, "Render time per case and method in seconds (default 5)")
        ->check(positive());
    c->add_option("-o,--output", o->markdown, "Also write the table as Markdown");
    c->add_option("--json", o->json, "Also write the rows as JSON");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli
