// imphoton sunload SCENE.json: the sun-load map of a scene's head-up display — the direct
// beam's illuminance on the LCD for every sun direction in the vehicle frame, through the
// windshield and the mirrors (sun/sunload_map.h), with its error per cell, the concentration
// E_lcd / E_normal, the luminance the sun-lit panel adds to the virtual image, and the worst
// direction. A false-colour map (PNG) and the whole map (JSON) on request.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "imphoton/analysis/false_color.h"
#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/io/png.h"
#include "imphoton/io/text_file.h"
#include "imphoton/sun/sunload_map.h"
#include "interrupt.h"

namespace imphoton::cli {

namespace {

using json = nlohmann::json;

struct SunloadOptions {
    std::string scene, png, json;
    sun::SunloadMapSettings map;
    double binMm = 2.5;
    std::string method = "photons";
    bool quiet = false;
};

// One cell's figures: concentrations with their errors, and lx, W/m² and reflex luminance
// for the clear-sky beam at that elevation.
json cellJson(const sun::SunloadCell& c, double reflexPerLx) {
    const sun::ReceiverLoad& l = c.load;
    const double en = c.normalLx;
    return {{"azimuth_deg", c.azimuthDeg},
            {"elevation_deg", c.elevationDeg},
            {"normal_illuminance_lx", en},
            {"concentration", l.peak},
            {"concentration_stderr", l.peakStdErr},
            {"mean_concentration", l.mean},
            {"mean_concentration_stderr", l.meanStdErr},
            {"peak_lx", l.peak * en},
            {"peak_stderr_lx", l.peakStdErr * en},
            {"mean_lx", l.mean * en},
            {"mean_stderr_lx", l.meanStdErr * en},
            {"peak_w_m2", l.peak * en / sun::kBeamEfficacyLmPerW},
            {"mean_w_m2", l.mean * en / sun::kBeamEfficacyLmPerW},
            {"reflex_peak_cd_m2", l.peak * en * reflexPerLx},
            {"reflex_mean_cd_m2", l.mean * en * reflexPerLx},
            {"samples_counted", l.hits}};
}

// Peak concentration over azimuth (x, 0° left) and elevation (y, 90° at the top).
void writeMapPng(const std::string& path, const sun::SunloadMap& m,
                 const sun::SunloadMapSettings& s) {
    constexpr int kCell = 8;
    analysis::LuminanceImage img;
    img.width = m.nAzimuth * kCell;
    img.height = m.nElevation * kCell;
    img.Y.resize(static_cast<size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int e = m.nElevation - 1 - y / kCell, a = x / kCell;
            img.Y[static_cast<size_t>(y) * img.width + x] =
                static_cast<float>(m.cells[static_cast<size_t>(e) * m.nAzimuth + a].load.peak);
        }
    analysis::FalseColorOptions fc;
    fc.logScale = false;
    fc.minCdM2 = 0;
    fc.maxCdM2 = std::max(1e-9, m.cells[m.worst].load.peak);
    fc.unit = "E_lcd/E_n";
    analysis::PlotAxes ax;
    ax.xMin = -0.5 * s.azimuthStepDeg;
    ax.xMax = ax.xMin + m.nAzimuth * s.azimuthStepDeg;
    ax.yMin = -0.5 * s.elevationStepDeg;
    ax.yMax = ax.yMin + m.nElevation * s.elevationStepDeg;
    ax.xTick = 45 * std::max(1.0, std::round(s.azimuthStepDeg / 45));
    ax.yTick = 15 * std::max(1.0, std::round(s.elevationStepDeg / 15));
    ax.xMin = ax.yMin = 0;  // ticks at whole angles; cells are centred on them
    ax.xLabel = "sun azimuth from straight ahead, clockwise (deg)";
    ax.yLabel = "sun elevation (deg)";
    ax.title = "Peak sun concentration on the LCD";
    fc.axes = ax;
    io::writePng(path, analysis::falseColorImage(img, fc), "sun-load map");
}

int run(const SunloadOptions& o) {
    const scenefile::SceneFile sf = scenefile::loadSceneFile(o.scene, meshLoader());
    if (!sf.hud)
        throw InputError(o.scene +
                         ": hud: the scene has no 'hud' block (sunload maps a HUD's LCD)");
    if (!(o.binMm > 0)) throw InputError("--bin-mm: must be > 0");
    const sun::HudSunload h = sun::makeHudSunload(sf.scene, *sf.hud, o.binMm);
    sun::SunloadMapSettings ms = o.map;
    ms.pathTracing = o.method == "pt";
    InterruptFlags flags;
    InterruptGuard guard(&flags);
    const auto onRound = [&](int rounds, double t) {
        if (!o.quiet)
            std::fprintf(
                stderr, "imphoton: sunload: round %d, %llu samples per direction, %.1f s\n", rounds,
                static_cast<unsigned long long>(rounds * o.map.photonsPerRound), t);
    };
    const sun::SunloadMap m = sun::sunloadMap(h, ms, onRound, &flags.stop);

    const sun::SunloadCell& w = m.cells[m.worst];
    json summary = {{"scene", o.scene},
                    {"receiver",
                     {{"size_mm", {2e3 * double{h.lcd.halfU}, 2e3 * double{h.lcd.halfV}}},
                      {"bins", {h.lcd.binsU, h.lcd.binsV}},
                      {"bin_size_mm", h.binSizeMm}}},
                    {"azimuth_step_deg", o.map.azimuthStepDeg},
                    {"elevation_step_deg", o.map.elevationStepDeg},
                    {"directions", m.cells.size()},
                    {"method", o.method},
                    {"samples_per_direction", m.photonsPerCell},
                    {"time_s", m.timeS},
                    {"normal_illuminance",
                     "clear-sky direct normal illuminance at each elevation (day of year " +
                         std::to_string(o.map.dayOfYear) + ", turbidity " +
                         formatNumber(o.map.turbidity, 3) + ")"},
                    {"luminous_efficacy_lm_per_w", sun::kBeamEfficacyLmPerW},
                    {"luminous_efficacy_source",
                     "direct solar beam, IES Lighting Handbook (90-105 lm/W with air mass)"},
                    {"reflex_cd_m2_per_lx", h.reflexPerLx},
                    {"worst", cellJson(w, h.reflexPerLx)}};
    std::printf("%s\n", summary.dump(2).c_str());
    if (!o.quiet)
        std::fprintf(stderr,
                     "imphoton: sunload: worst sun direction azimuth %g deg, elevation %g deg: "
                     "concentration %.3g +- %.2g (peak %.3g lx, %.3g W/m2 at %g lx normal)\n",
                     w.azimuthDeg, w.elevationDeg, w.load.peak, w.load.peakStdErr,
                     w.load.peak * w.normalLx, w.load.peak * w.normalLx / sun::kBeamEfficacyLmPerW,
                     w.normalLx);
    if (!o.json.empty()) {
        json full = summary;
        json cells = json::array();
        for (const sun::SunloadCell& c : m.cells) cells.push_back(cellJson(c, h.reflexPerLx));
        full["cells"] = std::move(cells);
        io::writeTextFileAtomically(o.json, full.dump(1) + "\n", "sun-load JSON");
    }
    if (!o.png.empty()) writeMapPng(o.png, m, o.map);
    return 0;
}

}  // namespace

Runner addSunloadCommand(CLI::App& app) {
    auto o = std::make_shared<SunloadOptions>();
    CLI::App* c = app.add_subcommand(
        "sunload",
        "Sun-load on the LCD of a scene's head-up display: for every sun direction in the\n"
        "vehicle frame (azimuth from straight ahead, clockwise seen from above, 0-360 deg, by\n"
        "elevation 0-90 deg) the direct beam's illuminance on the LCD through the windshield,\n"
        "the mirrors and the dashboard opening (caustic photons aimed at the opening), peak and\n"
        "mean over the panel with their standard errors, the concentration E_lcd / E_normal,\n"
        "and the luminance the sun-lit panel adds to the virtual image. Prints the worst\n"
        "direction as JSON. The map is the HUD's: the car and its optics, not the world's "
        "objects.");
    c->add_option("scene", o->scene, "Scene file with a \"hud\" block")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("-o,--output", o->png, "Write the map of peak concentration (PNG) here");
    c->add_option("--json", o->json, "Write the whole map (every direction) as JSON here");
    c->add_option("--azimuth-step", o->map.azimuthStepDeg, "Azimuth step in degrees (default 5)");
    c->add_option("--elevation-step", o->map.elevationStepDeg,
                  "Elevation step in degrees (default 5)");
    c->add_option("--time", o->map.timeS,
                  "Time budget in seconds: rounds of photons over every direction until spent, "
                  "at least one (default 60)");
    c->add_option("--photons-per-round", o->map.photonsPerRound,
                  "Photons per direction and round (default 20000)")
        ->check(CLI::PositiveNumber);
    c->add_option("--bin-mm", o->binMm, "Size of the LCD bins the peak is found on (default 2.5)");
    c->add_option("--seed", o->map.seed, "Random seed (default 1)");
    c->add_option("--method", o->method,
                  "photons (default: caustic photons from the sun) or pt (path tracing from the "
                  "LCD, which must find the solar disc by chance: a reference for comparison)")
        ->check(CLI::IsMember({"photons", "pt"}));
    c->add_flag("--quiet", o->quiet, "No progress on stderr");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli
