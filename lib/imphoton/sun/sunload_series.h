#pragma once
// Sun-load over time: the LCD's illuminance for the sun of each moment of a parked day or a
// drive — the solar position (NREL SPA) at the site, turned into the vehicle's frame by its
// heading, the clear-sky beam of that moment — traced as the map's cells are
// (sunload_map.h), with whether the sun is then inside the HUD's acceptance: the directions
// from which the optics focus it onto the LCD.
#include <string>
#include <vector>

#include "imphoton/core/process_team.h"
#include "imphoton/sky/civil_time.h"
#include "imphoton/sky/site_frame.h"
#include "imphoton/sky/solar_position.h"
#include "imphoton/sun/sunload_map.h"

namespace imphoton::sun {

/// One moment of the series: where the car is, which way it points, when.
struct Moment {
    sky::Site site;
    double headingDeg = 0;  ///< from north, clockwise
    double julianDayUt = 0;
    int dayOfYear = 1;
    int offsetMinutes = 0;  ///< for printing local time
};

/// Every stepMin minutes of the local calendar day `date` ("YYYY-MM-DD") at offset
/// offsetMinutes, parked at `site` with `headingDeg`. Throws InputError for a date that is not
/// a date ("--date: ...") or a step outside (0, 1440] minutes ("--step-min: ...").
std::vector<Moment> dayMoments(const sky::Site& site, double headingDeg, const std::string& date,
                               int offsetMinutes, double stepMin);

/// A drive: waypoint i reached at start + i stepMin minutes, heading along the geodesic to
/// the next (sky::routeHeadingsDeg). Throws InputError naming "--route" for fewer than two
/// waypoints.
std::vector<Moment> routeMoments(const std::vector<sky::Geodetic>& route, const sky::Site& site,
                                 const sky::CivilTime& start, double stepMin);

struct SeriesPoint {
    Moment moment;
    double sunAzimuthDeg = 0;  ///< in the vehicle frame, from straight ahead, clockwise
    double sunElevationDeg = 0;
    double normalLx = 0;  ///< clear-sky direct normal illuminance
    ReceiverLoad load;    ///< concentrations (zero with the sun down)
    /// The sun inside the HUD's acceptance: the optics focus it (peak concentration >= 1).
    bool inAcceptance = false;
};

/// photons per moment with the sun up; `turbidity` of the clear-sky beam. With a `team`
/// (core/process_team.h) the moments with the sun up are handed out to its ranks, and the
/// leader's result is the series one process computes (every number the same); the other
/// ranks get an empty list.
std::vector<SeriesPoint> sunloadSeries(const HudSunload& h, const std::vector<Moment>& moments,
                                       uint64_t photons, uint64_t seed, double turbidity = 2.5,
                                       const ProcessTeam* team = nullptr);

}  // namespace imphoton::sun
