#pragma once
// One file per subcommand; each registers its options on the CLI11 app and returns the
// function that runs it.
#include <CLI/CLI.hpp>
#include <functional>

#include "imphoton/scenefile/scene_file.h"
#include "imphoton/sky/site_frame.h"

namespace imphoton::cli {

using Runner = std::function<int()>;

Runner addRenderCommand(CLI::App& app);
Runner addConvergenceCommand(CLI::App& app);
Runner addSunCommand(CLI::App& app);
Runner addGlareCommand(CLI::App& app);
Runner addContrastCommand(CLI::App& app);
Runner addFalseColorCommand(CLI::App& app);
Runner addReportCommand(CLI::App& app);
Runner addValidateCommand(CLI::App& app);
Runner addHudCommand(CLI::App& app);
Runner addStudyCommand(CLI::App& app);
Runner addSunloadCommand(CLI::App& app);

/// A number for a JSON document: 6 significant digits, null when not finite.
std::string jsonNumber(double v);

/// Prints a JSON document and, when `path` is not empty, also writes it there.
void emitJson(const std::string& json, const std::string& path);

/// "Integrator: auto (default), pt (path tracer, the reference), ... or cpim (...)", from the
/// method registry.
std::string methodHelp();
/// The names --method accepts (auto and every method's).
std::vector<std::string> methodChoices();

/// A route file: one waypoint per line, "latitude, longitude" in degrees; '#' starts a
/// comment. Throws InputError naming the file and line.
std::vector<sky::Geodetic> readRouteFile(const std::string& path);

/// Number checks whose messages say the range in words ("--time: must be >= 0, got -1"):
/// CLI11's own print the range's bounds as a 300-digit number.
CLI::Validator nonNegative();
CLI::Validator positive();

/// The mesh reader of this build (VTK's readers when built with VTK, else none).
scenefile::MeshLoader meshLoader();

}  // namespace imphoton::cli
