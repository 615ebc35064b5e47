// imphoton convergence LOG.json... -o plot.svg: error against time on log-log axes, one curve
// per run (true error against the reference when the run had one, else the estimate).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "commands.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/io/svg_plot.h"

namespace imphoton::cli {

namespace {

struct ConvergenceOptions {
    std::vector<std::string> logs;
    std::string output = "convergence.svg";
    std::string title = "Error against run time";
    bool estimated = false;
};

int run(const ConvergenceOptions& o) {
    std::vector<io::PlotSeries> series;
    bool anyReference = false;
    for (const std::string& path : o.logs) {
        const io::LogSeries s = io::readConvergenceLog(path);
        io::PlotSeries p;
        p.label = s.method + " (" + std::filesystem::path(s.scene).stem().string() + ")";
        p.x = s.timeS;
        const bool hasRef =
            !o.estimated && std::any_of(s.referenceError.begin(), s.referenceError.end(),
                                        [](double v) { return std::isfinite(v); });
        anyReference |= hasRef;
        p.y = hasRef ? s.referenceError : s.estimatedError;
        series.push_back(std::move(p));
    }
    const std::string yLabel = anyReference ? "mean relative error against the reference"
                                            : "estimated relative error (RMS over lit pixels)";
    const std::string svg = io::logLogPlotSvg(series, o.title, "wall time (s)", yLabel);
    std::ofstream f(o.output);
    if (!f) throw std::runtime_error(o.output + ": cannot write");
    f << svg;
    std::printf("wrote %s (%zu run(s))\n", o.output.c_str(), series.size());
    return 0;
}

}  // namespace

Runner addConvergenceCommand(CLI::App& app) {
    auto o = std::make_shared<ConvergenceOptions>();
    CLI::App* c = app.add_subcommand(
        "convergence",
        "Plot error against wall time on log-log axes for one or more convergence logs (from\n"
        "'imphoton render --log'), one curve per run. Uses the true error against the reference\n"
        "where a run had --reference, else the run's own error estimate.");
    c->add_option("logs", o->logs, "Convergence logs (JSON)")->required()->check(CLI::ExistingFile);
    c->add_option("-o,--output", o->output, "Output SVG (default convergence.svg)");
    c->add_option("--title", o->title, "Plot title");
    c->add_flag("--estimated", o->estimated,
                "Plot the estimated error even where a reference error exists");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli
