// imphoton: the command line. One subcommand per file (render_command.cpp, ...).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.h"
#include "imphoton/core/error.h"

int main(int argc, char** argv) {
    CLI::App app{
        "imphoton — physically based lighting simulation: luminance images in cd/m² with a "
        "per-pixel\n"
        "error estimate, by stochastic bidirectional ray tracing with caustic photon and imphoton "
        "maps.\n"
        "Run 'imphoton SUBCOMMAND --help' for the options of each subcommand."};
    app.require_subcommand(1);
    app.set_version_flag("--version", "imphoton 0.1.0");
    const auto runRender = imphoton::cli::addRenderCommand(app);
    const auto runConvergence = imphoton::cli::addConvergenceCommand(app);
    const auto runSun = imphoton::cli::addSunCommand(app);
    const auto runGlare = imphoton::cli::addGlareCommand(app);
    const auto runContrast = imphoton::cli::addContrastCommand(app);
    const auto runFalseColor = imphoton::cli::addFalseColorCommand(app);
    const auto runReport = imphoton::cli::addReportCommand(app);
    const auto runValidate = imphoton::cli::addValidateCommand(app);
    const auto runHud = imphoton::cli::addHudCommand(app);
    const auto runStudy = imphoton::cli::addStudyCommand(app);
    const auto runSunload = imphoton::cli::addSunloadCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (app.got_subcommand("render")) return runRender();
        if (app.got_subcommand("convergence")) return runConvergence();
        if (app.got_subcommand("sun")) return runSun();
        if (app.got_subcommand("glare")) return runGlare();
        if (app.got_subcommand("contrast")) return runContrast();
        if (app.got_subcommand("falsecolor")) return runFalseColor();
        if (app.got_subcommand("report")) return runReport();
        if (app.got_subcommand("validate")) return runValidate();
        if (app.got_subcommand("hud")) return runHud();
        if (app.got_subcommand("study")) return runStudy();
        if (app.got_subcommand("sunload")) return runSunload();
    } catch (const imphoton::InputError& e) {
        std::fprintf(stderr, "imphoton: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "imphoton: failure: %s\n", e.what());
        return 3;
    }
    return 0;
}
