// imphoton sun: the sun's position and daylight magnitudes for a site and a moment, as JSON.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/site_frame.h"
#include "imphoton/sky/solar_position.h"

namespace imphoton::cli {

namespace {

struct SunOptions {
    double lat = 1000, lon = 1000;
    std::string time;
    std::string route;
    sky::Site site;
    std::string sky = "clear";
    double turbidity = 2.5;
};

std::string fixedNumber(double v, int digits = 6) {
    if (!std::isfinite(v)) return "null";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

int runRoute(const SunOptions& o) {
    const auto w = readRouteFile(o.route);
    const auto headings = sky::routeHeadingsDeg(w);
    const sky::CivilTime t = sky::parseIso8601(o.time);
    std::printf("{\n  \"time\": \"%s\",\n  \"waypoints\": [\n",
                sky::formatIso8601(sky::julianDay(t), t.offsetMinutes).c_str());
    for (size_t i = 0; i < w.size(); ++i) {
        sky::Site s = o.site;
        s.latitudeDeg = w[i].latitudeDeg;
        s.longitudeDeg = w[i].longitudeDeg;
        const sky::SolarPosition p = sky::solarPosition(sky::julianDay(t), s);
        const Vec3d d = p.directionEnu();
        const double h = headings[i] * std::numbers::pi / 180;
        // Vehicle frame: X to the right, Y forward, Z up.
        const Vec3d v{d.x * std::cos(h) - d.y * std::sin(h), d.x * std::sin(h) + d.y * std::cos(h),
                      d.z};
        double rel = std::fmod(p.azimuthDeg - headings[i] + 540.0, 360.0) - 180.0;
        std::printf(
            "    {\"latitude_deg\": %s, \"longitude_deg\": %s, \"heading_deg\": %s, "
            "\"sun_azimuth_deg\": %s, "
            "\"sun_elevation_deg\": %s, \"sun_relative_azimuth_deg\": %s, \"sun_vehicle\": [%s, "
            "%s, %s]}%s\n",
            fixedNumber(w[i].latitudeDeg).c_str(), fixedNumber(w[i].longitudeDeg).c_str(),
            fixedNumber(headings[i]).c_str(), fixedNumber(p.azimuthDeg).c_str(),
            fixedNumber(p.elevationDeg).c_str(), fixedNumber(rel).c_str(),
            fixedNumber(v.x, 9).c_str(), fixedNumber(v.y, 9).c_str(), fixedNumber(v.z, 9).c_str(),
            i + 1 < w.size() ? "," : "");
    }
    std::printf("  ]\n}\n");
    return 0;
}

int run(const SunOptions& o) {
    if (!o.route.empty()) return runRoute(o);
    if (o.lat > 900 || o.lon > 900) throw InputError("sun: give --lat and --lon, or --route");
    sky::Site s = o.site;
    s.latitudeDeg = o.lat;
    s.longitudeDeg = o.lon;
    const sky::CivilTime t = sky::parseIso8601(o.time);
    const sky::SkyCondition cond = sky::parseSkyCondition(o.sky);
    if (!(o.turbidity >= 1 && o.turbidity <= 10)) throw InputError("turbidity: must be in [1, 10]");
    const sky::Daylight day =
        sky::daylightAt(sky::julianDay(t), sky::dayOfYear(t), s, cond, o.turbidity);
    const sky::SolarPosition& p = day.sun;
    const sky::RiseTransitSet r = sky::riseTransitSet(t, s);
    const Vec3d d = day.sunEnu;
    auto when = [&](const std::optional<double>& jd) {
        return jd ? "\"" + sky::formatIso8601(*jd, t.offsetMinutes) + "\"" : std::string("null");
    };
    std::printf("{\n");
    std::printf("  \"time\": \"%s\",\n",
                sky::formatIso8601(sky::julianDay(t), t.offsetMinutes).c_str());
    std::printf("  \"latitude_deg\": %s,\n  \"longitude_deg\": %s,\n", fixedNumber(o.lat).c_str(),
                fixedNumber(o.lon).c_str());
    std::printf("  \"zenith_deg\": %s,\n", fixedNumber(p.zenithDeg).c_str());
    std::printf("  \"azimuth_deg\": %s,\n", fixedNumber(p.azimuthDeg).c_str());
    std::printf("  \"elevation_deg\": %s,\n", fixedNumber(p.elevationDeg).c_str());
    std::printf("  \"true_elevation_deg\": %s,\n", fixedNumber(p.trueElevationDeg).c_str());
    std::printf("  \"sun_enu\": [%s, %s, %s],\n", fixedNumber(d.x, 9).c_str(),
                fixedNumber(d.y, 9).c_str(), fixedNumber(d.z, 9).c_str());
    std::printf("  \"sunrise\": %s,\n", when(r.sunriseJd).c_str());
    std::printf("  \"transit\": %s,\n", when(r.transitJd).c_str());
    std::printf("  \"sunset\": %s,\n", when(r.sunsetJd).c_str());
    std::printf("  \"polar_day\": %s,\n  \"polar_night\": %s,\n", r.polarDay ? "true" : "false",
                r.polarNight ? "true" : "false");
    std::printf("  \"earth_sun_distance_au\": %s,\n", fixedNumber(p.earthSunDistanceAu, 9).c_str());
    std::printf("  \"equation_of_time_min\": %s,\n", fixedNumber(p.equationOfTimeMin).c_str());
    std::printf("  \"sky\": \"%s\",\n", o.sky.c_str());
    std::printf("  \"direct_normal_illuminance_lx\": %s,\n",
                fixedNumber(day.directNormalLx, 1).c_str());
    std::printf("  \"diffuse_horizontal_illuminance_lx\": %s,\n",
                fixedNumber(day.diffuseHorizontalLx, 1).c_str());
    std::printf("  \"global_horizontal_illuminance_lx\": %s,\n",
                fixedNumber(day.globalHorizontalLx, 1).c_str());
    std::printf("  \"algorithm\": \"NREL SPA (Reda & Andreas 2004), +-0.0003 deg\"\n}\n");
    return 0;
}

}  // namespace

Runner addSunCommand(CLI::App& app) {
    auto o = std::make_shared<SunOptions>();
    CLI::App* c = app.add_subcommand(
        "sun",
        "Solar position (NREL SPA, +-0.0003 deg) for a site and a moment, with sunrise, transit "
        "and\n"
        "sunset of that local day and clear-sky daylight illuminances, as JSON. Azimuth is "
        "measured\n"
        "from north, clockwise; sun_enu is the unit vector toward the sun (East, North, Up).");
    c->add_option("--lat", o->lat, "Latitude in degrees, north positive");
    c->add_option("--lon", o->lon, "Longitude in degrees, east positive");
    c->add_option("--route", o->route,
                  "Route file, one 'latitude, longitude' per line: prints, per waypoint, the "
                  "vehicle's heading "
                  "(geodesic, from north clockwise) and the sun relative to the vehicle")
        ->check(CLI::ExistingFile);
    c->add_option("--time", o->time,
                  "ISO 8601 time with its UTC offset, e.g. 2026-06-21T08:30:00+02:00")
        ->required();
    c->add_option("--elevation", o->site.elevationM, "Site elevation in metres (default 0)");
    c->add_option("--pressure", o->site.pressureMbar,
                  "Mean air pressure in mbar, for refraction (default 1013.25)");
    c->add_option("--temperature", o->site.temperatureC,
                  "Mean air temperature in C, for refraction (default 12)");
    c->add_option("--delta-t", o->site.deltaTS,
                  "TT - UT1 in seconds (default 69.2, about right for 2020-2030)");
    c->add_option("--sky", o->sky,
                  "Sky condition for the illuminances: clear (default), partly-cloudy, overcast");
    c->add_option("--turbidity", o->turbidity,
                  "CIE luminous turbidity T_v for the clear-sky beam (default 2.5)");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli
