#pragma once
// Solar position by the NREL Solar Position Algorithm (Reda & Andreas 2004, Solar Energy
// 76:577–589, with the 2007 corrigendum), stated accuracy ±0.0003° in zenith and azimuth for
// the years −2000…6000; the residual is dominated by the ΔT input. Chosen because it is the
// accuracy bar of the issue, and its published worked example lets us check every step.
// Implemented from the paper; the periodic-term tables are in spa_tables.h.
#include <optional>

#include "imphoton/core/vec.h"
#include "imphoton/sky/civil_time.h"

namespace imphoton::sky {

struct Site {
    double latitudeDeg = 0;   ///< north positive, [-90, 90]
    double longitudeDeg = 0;  ///< east positive, [-180, 180]
    double elevationM = 0;
    double pressureMbar = 1013.25;    ///< annual mean, for refraction
    double temperatureC = 12;         ///< annual mean, for refraction
    double deltaTS = 69.2;            ///< TT − UT1 in seconds (2026: about 69 s)
    double atmosRefractDeg = 0.5667;  ///< refraction at sunrise/sunset
};

struct SolarPosition {
    double julianDay = 0;
    double zenithDeg = 0;         ///< topocentric, refraction-corrected
    double elevationDeg = 0;      ///< 90 − zenith
    double trueElevationDeg = 0;  ///< without refraction
    double azimuthDeg = 0;        ///< from north, clockwise (eastward)
    double hourAngleDeg = 0;      ///< observer's local hour angle H (geocentric)
    double declinationDeg = 0;    ///< topocentric
    double earthSunDistanceAu = 0;
    double equationOfTimeMin = 0;
    // Intermediate values of the paper's worked example, for tests.
    double heliocentricLongitudeDeg = 0, heliocentricLatitudeDeg = 0;
    double nutationLongitudeDeg = 0, nutationObliquityDeg = 0, trueObliquityDeg = 0;
    /// Unit vector toward the sun in the site's East-North-Up frame.
    Vec3d directionEnu() const;
};

/// Throws InputError naming the field for values outside the algorithm's domain.
void validateSite(const Site& site);
SolarPosition solarPosition(double julianDayUt, const Site& site);

struct RiseTransitSet {
    double transitJd = 0;                       ///< Julian days (UT)
    std::optional<double> sunriseJd, sunsetJd;  ///< empty in polar day or polar night
    bool polarDay = false, polarNight = false;
};
/// For the local calendar day of `day` (its date and offset are used), Reda & Andreas
/// appendix A.2, with the sun's upper limb and refraction (h0' = −0.8333°).
RiseTransitSet riseTransitSet(const CivilTime& day, const Site& site);

}  // namespace imphoton::sky
