// imphoton report LOG.json... -o report.html: one self-contained HTML page.
#include <cstdio>
#include <fstream>
#include <memory>

#include "commands.h"
#include "imphoton/study/report.h"

namespace imphoton::cli {

Runner addReportCommand(CLI::App& app) {
    auto o = std::make_shared<study::ReportOptions>();
    auto out = std::make_shared<std::string>("report.html");
    CLI::App* c = app.add_subcommand(
        "report",
        "A self-contained HTML report of one or more renders (their convergence logs name the "
        "EXR):\n"
        "false-colour images, glare metrics and sources for fisheye images, contrast and "
        "visibility of\n"
        "a target with --target/--background masks, and error against run time.");
    c->add_option("logs", o->logs, "Convergence logs from 'imphoton render'")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("-o,--output", *out, "Output HTML (default report.html)");
    c->add_option("--target", o->targetMask, "Target mask (PNG) for the contrast table");
    c->add_option("--background", o->backgroundMask,
                  "Background mask (PNG) for the contrast table");
    c->add_option("--glare-threshold", o->glareThresholdCdM2,
                  "Glare-source threshold in cd/m² (default 2000)");
    c->add_option("--age", o->ageYears,
                  "Observer age in years (default: as glare and contrast, 25 for the veiling "
                  "luminance, 23 for visibility)");
    c->add_option("--title", o->title, "Page title");
    return [o, out] {
        const std::string html = study::makeReport(*o);
        std::ofstream f(*out);
        if (!f) throw std::runtime_error(*out + ": cannot write");
        f << html;
        std::printf("wrote %s\n", out->c_str());
        return 0;
    };
}

}  // namespace imphoton::cli
