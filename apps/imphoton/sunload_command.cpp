// imphoton sunload SCENE.json: the sun-load map of a scene's head-up display — the direct
// beam's illuminance on the LCD for every sun direction in the vehicle frame, through the
// windshield and the mirrors (sun/sunload_map.h), with its error per cell, the concentration
// E_lcd / E_normal, the luminance the sun-lit panel adds to the virtual image, and the worst
// direction. A false-colour map (PNG) and the whole map (JSON) on request.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.h"
#include "imphoton/analysis/false_color.h"
#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/io/png.h"
#include "imphoton/io/svg_plot.h"
#include "imphoton/io/text_file.h"
#include "imphoton/sky/civil_time.h"
#include "imphoton/sun/sunload_map.h"
#include "imphoton/sun/sunload_series.h"
#include "interrupt.h"
#include "mpi_session.h"

namespace imphoton::cli {

namespace {

using json = nlohmann::json;

struct SunloadOptions {
    std::string scene, png, json;
    // The time series: a parked day (--date) or a drive (--route).
    std::string date, utcOffset, site, route, start, plot;
    std::optional<double> heading;
    double stepMin = 10;
    uint64_t photonsPerMoment = 200000;
    sun::SunloadMapSettings map;
    double binMm = 2.5;
    std::string method{sun::sunloadEstimators().front()->name};
    bool quiet = false;
};

// A load's figures for a beam of en lx: concentrations with their errors, lx, W/m² and the
// reflex luminance in the virtual image.
json loadJson(const sun::ReceiverLoad& l, double en, double reflexPerLx) {
    const double w = en / sun::kBeamEfficacyLmPerW;
    return {{"normal_illuminance_lx", en},
            {"concentration", l.peak},
            {"concentration_stderr", l.peakStdErr},
            {"mean_concentration", l.mean},
            {"mean_concentration_stderr", l.meanStdErr},
            {"peak_lx", l.peak * en},
            {"peak_stderr_lx", l.peakStdErr * en},
            {"mean_lx", l.mean * en},
            {"mean_stderr_lx", l.meanStdErr * en},
            {"peak_w_m2", l.peak * w},
            {"peak_stderr_w_m2", l.peakStdErr * w},
            {"mean_w_m2", l.mean * w},
            {"mean_stderr_w_m2", l.meanStdErr * w},
            {"reflex_peak_cd_m2", l.peak * en * reflexPerLx},
            {"reflex_mean_cd_m2", l.mean * en * reflexPerLx},
            {"samples_counted", l.hits}};
}

// One cell of the map, for the clear-sky beam at its elevation.
json cellJson(const sun::SunloadCell& c, double reflexPerLx) {
    json j = {{"azimuth_deg", c.azimuthDeg}, {"elevation_deg", c.elevationDeg}};
    j.update(loadJson(c.load, c.normalLx, reflexPerLx));
    return j;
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

// "+02:00" as minutes, through the ISO 8601 parser (its messages name the problem).
int parseOffset(const std::string& text) {
    try {
        return sky::parseIso8601("2000-01-01T00:00:00" + text).offsetMinutes;
    } catch (const InputError& e) {
        throw InputError("--utc-offset: '" + text + "' is not a UTC offset (+hh:mm or Z)");
    }
}

// "--site LAT,LON[,ELEVATION]", else the scene's environment site.
sky::Site siteOf(const SunloadOptions& o, const scenefile::SceneFile& sf) {
    if (o.site.empty()) {
        if (!sf.environment)
            throw InputError("--site: the scene has no environment.site; give --site LAT,LON");
        return sf.environment->site;
    }
    sky::Site s;
    double v[3] = {0, 0, 0};
    char c1 = 0, c2 = 0;
    std::istringstream is(o.site);
    const bool ok = (is >> v[0] >> c1 >> v[1]) && c1 == ',' &&
                    (is.eof() || ((is >> c2 >> v[2]) && c2 == ',' && is.eof()));
    if (!ok || std::fabs(v[0]) > 90 || std::fabs(v[1]) > 180)
        throw InputError("--site: '" + o.site +
                         "' must be LAT,LON[,ELEVATION] in degrees and metres");
    s.latitudeDeg = v[0], s.longitudeDeg = v[1], s.elevationM = v[2];
    return s;
}

json seriesPointJson(const sun::SeriesPoint& p, double reflexPerLx) {
    json j = {{"time", sky::formatIso8601(p.moment.julianDayUt, p.moment.offsetMinutes)},
              {"latitude_deg", p.moment.site.latitudeDeg},
              {"longitude_deg", p.moment.site.longitudeDeg},
              {"heading_deg", p.moment.headingDeg},
              {"sun_azimuth_deg", p.sunAzimuthDeg},
              {"sun_elevation_deg", p.sunElevationDeg},
              {"in_acceptance", p.inAcceptance}};
    j.update(loadJson(p.load, p.normalLx, reflexPerLx));
    return j;
}

// Time on x (hours from the first moment's local midnight, or of the drive), W/m² on y,
// the moments inside the acceptance shaded.
std::string seriesPlot(const std::vector<sun::SeriesPoint>& pts, bool day,
                       const std::string& what) {
    io::PlotSeries mean{"mean over the LCD", {}, {}}, peak{"peak (2.5 mm bin)", {}, {}};
    std::vector<io::PlotBand> bands;
    const double t0 = pts.front().moment.julianDayUt;
    for (size_t i = 0; i < pts.size(); ++i) {
        const sun::SeriesPoint& p = pts[i];
        const double h = (p.moment.julianDayUt - t0) * 24;
        const double k = p.normalLx / sun::kBeamEfficacyLmPerW;
        mean.x.push_back(h), mean.y.push_back(p.load.mean * k);
        peak.x.push_back(h), peak.y.push_back(p.load.peak * k);
        if (p.inAcceptance) {
            const double half = pts.size() > 1 ? 12 * (pts[1].moment.julianDayUt - t0) : 0.1;
            bands.push_back({h - half, h + half, bands.empty() ? "sun in acceptance" : ""});
        }
    }
    return io::linearPlotSvg({peak, mean}, "Sun-load on the LCD, " + what,
                             day ? "local time (h)" : "time from the start (h)", "W/m2", bands,
                             day ? 3 : 0);
}

int runSeries(const SunloadOptions& o, const scenefile::SceneFile& sf, const sun::HudSunload& h) {
    const sky::Site site = siteOf(o, sf);
    const bool vehicleFrame = sf.environment && sf.environment->frame.vehicle;
    std::vector<sun::Moment> moments;
    std::string what;
    if (!o.route.empty()) {
        const std::string startText =
            !o.start.empty() ? o.start
            : sf.environment ? sky::formatIso8601(sky::julianDay(sf.environment->time),
                                                  sf.environment->time.offsetMinutes)
                             : throw InputError("--start: give the drive's start time (ISO 8601)");
        sky::CivilTime start;
        try {
            start = sky::parseIso8601(startText);
        } catch (const InputError& e) {
            throw InputError(std::string("--start: ") + e.what());
        }
        moments = sun::routeMoments(readRouteFile(o.route), site, start, o.stepMin);
        what = "drive of " + o.route;
    } else {
        const int offset = !o.utcOffset.empty() ? parseOffset(o.utcOffset)
                           : sf.environment     ? sf.environment->time.offsetMinutes
                                                : 0;
        const double heading =
            o.heading.value_or(vehicleFrame ? sf.environment->frame.headingDeg : 0);
        moments = sun::dayMoments(site, heading, o.date, offset, o.stepMin);
        what = "parked on " + o.date + ", heading " + formatNumber(heading, 4) + " deg";
    }
    const MpiSession& mpi = MpiSession::current();
    const auto pts = sun::sunloadSeries(h, moments, o.photonsPerMoment, o.map.seed, o.map.turbidity,
                                        mpi.distributed() ? &mpi : nullptr);
    if (!mpi.leader()) return 0;
    json series = json::array();
    for (const sun::SeriesPoint& p : pts) series.push_back(seriesPointJson(p, h.reflexPerLx));
    json doc = {{"scene", o.scene},
                {"series", what},
                {"luminous_efficacy_lm_per_w", sun::kBeamEfficacyLmPerW},
                {"normal_illuminance", "clear-sky direct normal illuminance of each moment"},
                {"acceptance", "peak concentration >= 1: the optics focus the sun onto the LCD"},
                {"photons_per_moment", o.photonsPerMoment},
                {"points", series}};
    emitJson(doc.dump(1) + "\n", o.json);
    if (!o.plot.empty())
        io::writeTextFileAtomically(o.plot, seriesPlot(pts, o.route.empty(), what),
                                    "sun-load plot");
    return 0;
}

int run(const SunloadOptions& o) {
    const scenefile::SceneFile sf = scenefile::loadSceneFile(o.scene, meshLoader());
    if (!sf.hud)
        throw InputError(o.scene +
                         ": hud: the scene has no 'hud' block (sunload maps a HUD's LCD)");
    if (!(o.binMm > 0)) throw InputError("--bin-mm: must be > 0");
    const sun::HudSunload h = sun::makeHudSunload(sf.scene, *sf.hud, o.binMm);
    if (!o.date.empty() || !o.route.empty()) {
        // The series traces photons at each moment; path tracing is the map's reference only.
        if (sun::findSunloadEstimator(o.method) != sun::sunloadEstimators().front())
            throw InputError("--method " + o.method + ": the time series (--date, --route) " +
                             "traces " + std::string(sun::sunloadEstimators().front()->name) +
                             "; --method applies to the map");
        return runSeries(o, sf, h);
    }
    sun::SunloadMapSettings ms = o.map;
    ms.estimator = sun::findSunloadEstimator(o.method);  // the option's check knows the names
    InterruptFlags flags;
    InterruptGuard guard(&flags);
    // Under MPI the ranks trace the sun directions in turn; rank 0 reports.
    const MpiSession& mpi = MpiSession::current();
    const bool quiet = o.quiet || !mpi.leader();
    const auto onRound = [&](int rounds, double t) {
        if (!quiet)
            std::fprintf(
                stderr, "imphoton: sunload: round %d, %llu samples per direction, %.1f s\n", rounds,
                static_cast<unsigned long long>(rounds * o.map.photonsPerRound), t);
    };
    const sun::SunloadMap m =
        sun::sunloadMap(h, ms, onRound, &flags.stop, mpi.distributed() ? &mpi : nullptr);
    if (!mpi.leader()) return 0;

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
        "objects.\nWith --date (a parked day) or --route (a drive): the time series of the "
        "sun-load instead, as JSON\nand an SVG plot (--plot). Under mpirun the ranks share the "
        "sun directions (or the moments);\nrank 0 prints the numbers one process would.");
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
        ->check(positive());
    c->add_option("--bin-mm", o->binMm, "Size of the LCD bins the peak is found on (default 2.5)");
    c->add_option("--seed", o->map.seed, "Random seed (default 1)");
    std::string methodHelp = "How the flux on the LCD is estimated:";
    for (const sun::SunloadEstimator* e : sun::sunloadEstimators())
        methodHelp += std::string(e == sun::sunloadEstimators().front() ? " " : "; or ") +
                      std::string(e->name) + " (" + std::string(e->description) +
                      (e == sun::sunloadEstimators().front() ? ", the default)" : ")");
    c->add_option("--method", o->method, methodHelp)
        ->check(CLI::IsMember(sun::sunloadEstimatorNames()));
    c->add_option("--date", o->date,
                  "A parked day (YYYY-MM-DD): the time series of the LCD's sun-load every "
                  "--step-min minutes, sun from the solar position of each moment");
    c->add_option("--route", o->route,
                  "A drive: route file, one 'latitude, longitude' per line; waypoint i passed at "
                  "--start + i x --step-min, heading along the geodesic to the next");
    c->add_option("--start", o->start,
                  "The drive's start (ISO 8601; default: the scene's environment.site.time)");
    c->add_option("--site", o->site,
                  "LAT,LON[,ELEVATION] of the parked car (default: the scene's environment.site)");
    c->add_option("--heading", o->heading,
                  "The parked car's heading from north, clockwise, degrees (default: the "
                  "scene's environment.vehicle_heading_deg, else 0)");
    c->add_option("--utc-offset", o->utcOffset,
                  "Local time's UTC offset for --date, e.g. +02:00 (default: the scene's)");
    c->add_option("--step-min", o->stepMin, "Minutes between moments (default 10)");
    c->add_option("--photons", o->photonsPerMoment,
                  "Photons per moment of the series (default 200000)")
        ->check(positive());
    c->add_option("--plot", o->plot,
                  "Write the series as an SVG plot (time on x, W/m2 on y, the sun's moments in "
                  "the HUD's acceptance shaded)");
    c->add_flag("--quiet", o->quiet, "No progress on stderr");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli
