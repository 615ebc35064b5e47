// Helpers shared by the subcommands: JSON output, the methods, the mesh reader of this build,
// route files.
#include "commands.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "imphoton/core/error.h"

#include "imphoton/render/method_registry.h"

#ifdef IMPHOTON_HAVE_VTK
#include "meshio/vtk_mesh_reader.h"
#endif

namespace imphoton::cli {

std::string jsonNumber(double v) {
    if (!std::isfinite(v)) return "null";
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

void emitJson(const std::string& json, const std::string& path) {
    std::fputs(json.c_str(), stdout);
    if (path.empty()) return;
    std::ofstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << json;
}

std::string methodHelp() {
    std::string h = "Integrator: auto (default)";
    const auto& all = methods();
    for (size_t i = 0; i < all.size(); ++i)
        h += std::string(i + 1 == all.size() ? " or " : ", ") + std::string(all[i]->name) + " (" +
             std::string(all[i]->description) + ")";
    return h;
}

std::vector<std::string> methodChoices() {
    return methodNames(true);
}

// A route file: one waypoint per line, "latitude, longitude" in degrees; '#' starts a comment.
std::vector<sky::Geodetic> readRouteFile(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the route file");
    std::vector<sky::Geodetic> w;
    std::string line;
    for (int n = 1; std::getline(f, line); ++n) {
        if (const auto c = line.find('#'); c != std::string::npos) line.resize(c);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        double lat, lon;
        char comma;
        std::istringstream is(line);
        if (!(is >> lat >> comma >> lon) || comma != ',')
            throw InputError(path + ":" + std::to_string(n) + ": expected 'latitude, longitude'");
        if (std::fabs(lat) > 90 || std::fabs(lon) > 180)
            throw InputError(path + ":" + std::to_string(n) +
                             ": latitude or longitude out of range");
        w.push_back({lat, lon, 0});
    }
    return w;
}

scenefile::MeshLoader meshLoader() {
#ifdef IMPHOTON_HAVE_VTK
    return [](const std::string& path) { return vtkio::readMesh(path); };
#else
    return {};
#endif
}

namespace {

// The check of a number against a bound, with the message in words.
CLI::Validator numberCheck(bool strict, const std::string& description) {
    return CLI::Validator(
        [strict](std::string& text) -> std::string {
            double v = 0;
            try {
                size_t used = 0;
                v = std::stod(text, &used);
                if (used != text.size()) throw std::invalid_argument("trailing characters");
            } catch (const std::exception&) {
                return "must be a number, got '" + text + "'";
            }
            if (!std::isfinite(v)) return "must be a finite number, got " + text;
            if (strict ? v > 0 : v >= 0) return {};
            return std::string(strict ? "must be > 0" : "must be >= 0") + ", got " + text;
        },
        description);
}

}  // namespace

CLI::Validator nonNegative() {
    return numberCheck(false, "NUMBER >= 0");
}

CLI::Validator positive() {
    return numberCheck(true, "NUMBER > 0");
}

}  // namespace imphoton::cli
