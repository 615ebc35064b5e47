#include "imphoton/sun/sunload_series.h"

#include <cmath>
#include <cstdio>

#include "imphoton/core/error.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/environment.h"
#include "imphoton/sky/site_frame.h"

namespace imphoton::sun {

namespace {

void checkStep(double stepMin) {
    if (!(stepMin > 0 && stepMin <= 1440))
        throw InputError("--step-min: must be in (0, 1440] minutes");
}

Moment momentAt(const sky::Site& site, double headingDeg, const sky::CivilTime& t,
                double minutesLater) {
    Moment m;
    m.site = site;
    m.headingDeg = headingDeg;
    m.julianDayUt = sky::julianDay(t) + minutesLater / 1440.0;
    m.dayOfYear = sky::dayOfYear(t);
    m.offsetMinutes = t.offsetMinutes;
    return m;
}

}  // namespace

std::vector<Moment> dayMoments(const sky::Site& site, double headingDeg, const std::string& date,
                               int offsetMinutes, double stepMin) {
    checkStep(stepMin);
    int y, mo, d;
    char tail;
    if (std::sscanf(date.c_str(), "%4d-%2d-%2d%c", &y, &mo, &d, &tail) != 3 || date.size() != 10 ||
        mo < 1 || mo > 12 || d < 1 || d > sky::daysInMonth(y, mo))
        throw InputError("--date: '" + date + "' is not a date (YYYY-MM-DD)");
    sky::CivilTime t;
    t.year = y, t.month = mo, t.day = d;
    t.offsetMinutes = offsetMinutes;
    std::vector<Moment> out;
    for (double m = 0; m <= 1440 + 1e-9; m += stepMin)
        out.push_back(momentAt(site, headingDeg, t, m));
    return out;
}

std::vector<Moment> routeMoments(const std::vector<sky::Geodetic>& route, const sky::Site& site,
                                 const sky::CivilTime& start, double stepMin) {
    checkStep(stepMin);
    if (route.size() < 2)
        throw InputError("--route: needs at least two waypoints, got " +
                         std::to_string(route.size()));
    std::vector<double> headings;
    try {
        headings = sky::routeHeadingsDeg(route);
    } catch (const InputError& e) {
        throw InputError(std::string("--route: ") + e.what());
    }
    std::vector<Moment> out;
    for (size_t i = 0; i < route.size(); ++i) {
        sky::Site s = site;
        s.latitudeDeg = route[i].latitudeDeg;
        s.longitudeDeg = route[i].longitudeDeg;
        out.push_back(momentAt(s, headings[i], start, static_cast<double>(i) * stepMin));
    }
    return out;
}

std::vector<SeriesPoint> sunloadSeries(const HudSunload& h, const std::vector<Moment>& moments,
                                       uint64_t photons, uint64_t seed, double turbidity,
                                       const ProcessTeam* team) {
    std::vector<SeriesPoint> out;
    std::vector<Vec3d> toSun;  // in the vehicle frame
    std::vector<long> sunUp;
    for (size_t i = 0; i < moments.size(); ++i) {
        SeriesPoint p;
        p.moment = moments[i];
        const sky::Daylight day =
            sky::daylightAt(p.moment.julianDayUt, p.moment.dayOfYear, p.moment.site,
                            sky::SkyCondition::Clear, turbidity);
        sky::SceneFrame frame;
        frame.vehicle = true;
        frame.headingDeg = p.moment.headingDeg;
        toSun.push_back(frame.fromEnu(day.sunEnu));
        p.sunElevationDeg = day.sun.elevationDeg;
        p.sunAzimuthDeg = std::fmod(day.sun.azimuthDeg - p.moment.headingDeg + 720.0, 360.0);
        p.normalLx = day.directNormalLx;
        if (p.normalLx > 0 && toSun.back().z > 0) sunUp.push_back(static_cast<long>(i));
        out.push_back(std::move(p));
    }
    LoadSettings ls;
    ls.seed = seed;
    // Photons of moment i: the moment's own random stream, whichever rank traces them.
    const auto trace = [&](long i) {
        return traceSunOnReceiver(*h.scene, h.lcd, h.aim, toFloat(toSun[i]), ls,
                                  static_cast<size_t>(i), 0, photons);
    };
    const auto finish = [&](long i, const ReceiverTally& t) {
        out[i].load = t.load(h.lcd);
        out[i].inAcceptance = out[i].load.peak >= 1;
    };
    if (team && team->size() > 1) {
        // The moments with the sun up cost the same: handed out in time order.
        shareWork(
            *team, sunUp, [&](long i, const std::function<void()>&) { return trace(i).bytes(); },
            [&](long i, int, const std::string& b) { finish(i, ReceiverTally::fromBytes(b)); });
        if (team->rank() != 0) return {};
    } else {
        for (long i : sunUp) finish(i, trace(i));
    }
    return out;
}

}  // namespace imphoton::sun
