// imphoton sun: the sun's position and daylight magnitudes for a site and a moment, as JSON.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/solar_position.h"

namespace imphoton::cli {

namespace {

struct SunOptions {
    double lat = 1000, lon = 1000;
    std::string time;
    sky::Site site;
    std::string sky = "clear";
    double turbidity = 2.5;
};

std::string num(double v, int digits = 6) {
    if (!std::isfinite(v)) return "null";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

int dayOfYear(const sky::CivilTime& t) {
    int d = t.day;
    for (int m = 1; m < t.month; ++m) d += sky::daysInMonth(t.year, m);
    return d;
}

int run(const SunOptions& o) {
    sky::Site s = o.site;
    s.latitudeDeg = o.lat;
    s.longitudeDeg = o.lon;
    const sky::CivilTime t = sky::parseIso8601(o.time);
    const sky::SkyCondition cond = sky::parseSkyCondition(o.sky);
    if (!(o.turbidity >= 1 && o.turbidity <= 10)) throw InputError("turbidity: must be in [1, 10]");
    const sky::SolarPosition p = sky::solarPosition(sky::julianDay(t), s);
    const sky::RiseTransitSet r = sky::riseTransitSet(t, s);
    const Vec3d d = p.directionEnu();
    const double dni =
        sky::directNormalIlluminance(p.zenithDeg, s.pressureMbar, dayOfYear(t), o.turbidity, cond);
    const double dhi = sky::diffuseHorizontalIlluminance(p.elevationDeg, cond);
    auto when = [&](const std::optional<double>& jd) {
        return jd ? "\"" + sky::formatIso8601(*jd, t.offsetMinutes) + "\"" : std::string("null");
    };
    std::printf("{\n");
    std::printf("  \"time\": \"%s\",\n",
                sky::formatIso8601(sky::julianDay(t), t.offsetMinutes).c_str());
    std::printf("  \"latitude_deg\": %s,\n  \"longitude_deg\": %s,\n", num(o.lat).c_str(),
                num(o.lon).c_str());
    std::printf("  \"zenith_deg\": %s,\n", num(p.zenithDeg).c_str());
    std::printf("  \"azimuth_deg\": %s,\n", num(p.azimuthDeg).c_str());
    std::printf("  \"elevation_deg\": %s,\n", num(p.elevationDeg).c_str());
    std::printf("  \"true_elevation_deg\": %s,\n", num(p.trueElevationDeg).c_str());
    std::printf("  \"sun_enu\": [%s, %s, %s],\n", num(d.x, 9).c_str(), num(d.y, 9).c_str(),
                num(d.z, 9).c_str());
    std::printf("  \"sunrise\": %s,\n", when(r.sunriseJd).c_str());
    std::printf("  \"transit\": %s,\n", when(r.transitJd).c_str());
    std::printf("  \"sunset\": %s,\n", when(r.sunsetJd).c_str());
    std::printf("  \"polar_day\": %s,\n  \"polar_night\": %s,\n", r.polarDay ? "true" : "false",
                r.polarNight ? "true" : "false");
    std::printf("  \"earth_sun_distance_au\": %s,\n", num(p.earthSunDistanceAu, 9).c_str());
    std::printf("  \"equation_of_time_min\": %s,\n", num(p.equationOfTimeMin).c_str());
    std::printf("  \"sky\": \"%s\",\n", o.sky.c_str());
    std::printf("  \"direct_normal_illuminance_lx\": %s,\n", num(dni, 1).c_str());
    std::printf("  \"diffuse_horizontal_illuminance_lx\": %s,\n", num(dhi, 1).c_str());
    std::printf("  \"global_horizontal_illuminance_lx\": %s,\n",
                num(dhi + dni * std::max(0.0, d.z), 1).c_str());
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
    c->add_option("--lat", o->lat, "Latitude in degrees, north positive")->required();
    c->add_option("--lon", o->lon, "Longitude in degrees, east positive")->required();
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
