// "environment": the site, the moment and the sky; the builder makes the sun and sky lights
// (sky/environment.h) and places geographic objects with its site.
#include "imphoton/core/error.h"
#include "imphoton/scenefile/blocks.h"
#include "imphoton/sky/cie_sky.h"

namespace imphoton::scenefile::detail {

namespace {

sky::Site parseSite(Node& n, sky::CivilTime* t) {
    Node site = n.child("site");
    sky::Site s;
    s.latitudeDeg = site.number("latitude");
    s.longitudeDeg = site.number("longitude");
    s.elevationM = site.number("elevation", 0);
    s.pressureMbar = site.number("pressure", s.pressureMbar);
    s.temperatureC = site.number("temperature", s.temperatureC);
    s.deltaTS = site.number("delta_t", s.deltaTS);
    const std::string timeText = site.string("time");
    try {
        *t = sky::parseIso8601(timeText);
        sky::validateSite(s);
    } catch (const InputError& e) {
        site.fail(e.what());
    }
    site.finish();
    return s;
}

// "route": the waypoints as [latitude, longitude].
std::vector<sky::Geodetic> parseRoute(Node& n) {
    const json& r = n.get("route");
    if (!r.is_array()) n.failAt(n.keyPath("route"), "must be an array of [latitude, longitude]");
    std::vector<sky::Geodetic> w;
    for (size_t i = 0; i < r.size(); ++i) {
        if (!r[i].is_array() || r[i].size() != 2 || !r[i][0].is_number() || !r[i][1].is_number())
            n.failAt(n.keyPath("route") + "[" + std::to_string(i) + "]",
                     "must be [latitude, longitude]");
        w.push_back({r[i][0].get<double>(), r[i][1].get<double>(), 0});
    }
    return w;
}

}  // namespace

void parseEnvironment(Node n, SceneBuilder& b) {
    sky::EnvironmentDesc e;
    e.site = parseSite(n, &e.time);
    try {
        e.cieSkyType = sky::cieSkyTypeFromName(n.string("sky", "cie-clear"));
    } catch (const InputError& err) {
        n.failAt(n.keyPath("sky"), err.what());
    }
    e.turbidity = n.number("turbidity", e.turbidity);
    if (!(e.turbidity >= 1 && e.turbidity <= 10))
        n.failAt(n.keyPath("turbidity"), "must be in [1, 10]");
    e.nightSkyLuminance = n.number("night_sky_luminance", e.nightSkyLuminance);
    if (e.nightSkyLuminance < 0) n.failAt(n.keyPath("night_sky_luminance"), "must not be negative");
    e.groundReflectance = n.number("ground_reflectance", 0);
    if (e.groundReflectance < 0 || e.groundReflectance > 1)
        n.failAt(n.keyPath("ground_reflectance"), "must be in [0, 1]");
    e.frame.vehicle = n.has("vehicle_heading_deg");
    e.frame.headingDeg = n.number("vehicle_heading_deg", 0);
    std::vector<sky::Geodetic> route;
    int routeIndex = 0;
    const bool hasRoute = n.has("route");
    if (hasRoute) {
        // The vehicle's heading at one waypoint of a route (geodesic, GeographicLib).
        if (e.frame.vehicle) n.fail("give either vehicle_heading_deg or route, not both");
        route = parseRoute(n);
        routeIndex = n.integer("route_index", 0);
    }
    // Measured illuminances instead of the clear-sky model's.
    auto measured = [&](const char* key, std::optional<double>* v) {
        if (!n.has(key)) return;
        *v = n.number(key);
        if (**v < 0) n.failAt(n.keyPath(key), "must not be negative");
    };
    measured("direct_normal_illuminance", &e.directNormalLx);
    measured("diffuse_horizontal_illuminance", &e.diffuseHorizontalLx);
    n.finish();
    if (!hasRoute)
        b.setEnvironment(std::move(e));
    else
        b.setEnvironmentRoute(std::move(e), route,
                              routeIndex < 0 ? route.size() : static_cast<size_t>(routeIndex));
}

}  // namespace imphoton::scenefile::detail
