// NREL SPA against the published worked example (Reda & Andreas 2004, Table A5.1; spa_tester)
// and further reference values computed with the NREL SPA reference code.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/error.h"
#include "imphoton/sky/cie_sky.h"
#include "imphoton/sky/daylight.h"
#include "imphoton/sky/site_frame.h"
#include "imphoton/sky/solar_position.h"

using namespace imphoton;
using namespace imphoton::sky;

namespace {

Site golden() {
    Site s;
    s.latitudeDeg = 39.742476;
    s.longitudeDeg = -105.1786;
    s.elevationM = 1830.14;
    s.pressureMbar = 820;
    s.temperatureC = 11;
    s.deltaTS = 67;
    s.atmosRefractDeg = 0.5667;
    return s;
}

// Seconds of the local day of a Julian day (UT) written in the given offset.
double localSeconds(double jd, int offsetMinutes) {
    const double f = jd + 0.5 + offsetMinutes / 1440.0;
    return (f - std::floor(f)) * 86400.0;
}
double hms(int h, int m, int s) {
    return h * 3600.0 + m * 60.0 + s;
}

}  // namespace

TEST(Spa, PublishedExampleEveryStep) {
    const CivilTime t = parseIso8601("2003-10-17T12:30:30-07:00");
    const double jd = julianDay(t);
    EXPECT_NEAR(jd, 2452930.312847, 1e-6);
    const SolarPosition p = solarPosition(jd, golden());
    EXPECT_NEAR(p.heliocentricLongitudeDeg, 24.0182616917, 1e-7);
    EXPECT_NEAR(p.heliocentricLatitudeDeg, -0.0001011219, 1e-9);
    EXPECT_NEAR(p.earthSunDistanceAu, 0.9965422974, 1e-9);
    EXPECT_NEAR(p.nutationLongitudeDeg, -0.003998404, 1e-8);
    EXPECT_NEAR(p.nutationObliquityDeg, 0.001666568, 1e-8);
    EXPECT_NEAR(p.trueObliquityDeg, 23.440465, 1e-6);
    EXPECT_NEAR(p.hourAngleDeg, 11.105902, 1e-5);
    // The bar: 0.001° in zenith and azimuth (the table gives 6 decimals).
    EXPECT_NEAR(p.zenithDeg, 50.111622, 1e-5);
    EXPECT_NEAR(p.azimuthDeg, 194.340241, 1e-5);
    EXPECT_NEAR(p.trueElevationDeg, 39.872046, 1e-5);
    EXPECT_NEAR(p.equationOfTimeMin, 14.641511, 1e-4);
}

TEST(Spa, PublishedExampleSunriseTransitSunset) {
    const CivilTime t = parseIso8601("2003-10-17T12:30:30-07:00");
    const RiseTransitSet r = riseTransitSet(t, golden());
    ASSERT_TRUE(r.sunriseJd && r.sunsetJd);
    // C tester: sunrise 06:12:43 and transit 11:46:04 local. Its sunset, 17:20:19, is 88 s
    // away from what klausbrunner/solarpositioning's test expects (17:18:51 +- 1 min) and from
    // ours (17:18:52); at our sunset time the sun's centre is at the -0.8333° that defines
    // sunset (tested below), so we check against the self-consistent value.
    EXPECT_NEAR(localSeconds(*r.sunriseJd, -420), hms(6, 12, 43), 5);
    EXPECT_NEAR(localSeconds(r.transitJd, -420), hms(11, 46, 4), 2);
    EXPECT_NEAR(localSeconds(*r.sunsetJd, -420), hms(17, 18, 51), 60);
    EXPECT_EQ(formatIso8601(r.transitJd, -420).substr(0, 19), "2003-10-17T11:46:05");
}

TEST(Spa, SouthernHemisphereAndLeapYear) {
    // SPA web calculator, lat -35, lon 0, UTC, delta T 65 s. 1996 and 2004 are leap years.
    Site s;
    s.latitudeDeg = -35;
    s.longitudeDeg = 0;
    s.deltaTS = 65;
    auto check = [&](const char* day, int rh, int rm, int rs, int th, int tm, int ts, int sh,
                     int sm, int ss) {
        const RiseTransitSet r = riseTransitSet(parseIso8601(day), s);
        ASSERT_TRUE(r.sunriseJd && r.sunsetJd) << day;
        EXPECT_NEAR(localSeconds(*r.sunriseJd, 0), hms(rh, rm, rs), 60) << day;
        EXPECT_NEAR(localSeconds(r.transitJd, 0), hms(th, tm, ts), 5) << day;
        EXPECT_NEAR(localSeconds(*r.sunsetJd, 0), hms(sh, sm, ss), 60) << day;
    };
    check("1996-07-05T00:00:00Z", 7, 8, 15, 12, 4, 36, 17, 1, 4);
    check("2004-12-04T00:00:00Z", 4, 38, 57, 11, 50, 22, 19, 2, 3);
}

TEST(Spa, PolarDayAndPolarNight) {
    Site s;
    s.latitudeDeg = 70.978056;
    s.longitudeDeg = 25.974722;
    s.deltaTS = 68;
    const RiseTransitSet day = riseTransitSet(parseIso8601("2015-06-17T12:00:00+02:00"), s);
    EXPECT_TRUE(day.polarDay);
    EXPECT_FALSE(day.sunriseJd.has_value());
    EXPECT_NEAR(localSeconds(day.transitJd, 120), hms(12, 16, 55), 60);
    const RiseTransitSet night = riseTransitSet(parseIso8601("2015-01-17T12:00:00+01:00"), s);
    EXPECT_TRUE(night.polarNight);
    EXPECT_FALSE(night.sunsetJd.has_value());
}

TEST(Spa, AucklandAcrossTheDateLine) {
    // klausbrunner/solarpositioning reference (+-1 min), UTC+12.
    Site s;
    s.latitudeDeg = -36.8406;
    s.longitudeDeg = 174.74;
    s.deltaTS = 68;
    const RiseTransitSet r = riseTransitSet(parseIso8601("2015-06-17T12:00:00+12:00"), s);
    ASSERT_TRUE(r.sunriseJd && r.sunsetJd);
    EXPECT_NEAR(localSeconds(*r.sunriseJd, 720), hms(7, 32, 26), 60);
    EXPECT_NEAR(localSeconds(r.transitJd, 720), hms(12, 21, 46), 60);
    EXPECT_NEAR(localSeconds(*r.sunsetJd, 720), hms(17, 11, 3), 60);
    EXPECT_EQ(formatIso8601(*r.sunriseJd, 720).substr(0, 10), "2015-06-17");
}

TEST(Spa, SunAtTheHorizonAtSunset) {
    // At the computed sunset the sun's centre is 0.8333° below the horizon (upper limb and
    // refraction), and the refraction-corrected elevation is close to -0.27°.
    const Site s = golden();
    const RiseTransitSet r = riseTransitSet(parseIso8601("2003-10-17T12:00:00-07:00"), s);
    const SolarPosition p = solarPosition(*r.sunsetJd, s);
    EXPECT_NEAR(p.trueElevationDeg, -0.8333, 0.02);
}

TEST(Spa, DirectionInTheSiteFrame) {
    const SolarPosition p =
        solarPosition(julianDay(parseIso8601("2003-10-17T12:30:30-07:00")), golden());
    const Vec3d d = p.directionEnu();
    EXPECT_NEAR(length(d), 1.0, 1e-12);
    EXPECT_NEAR(std::asin(d.z) * 180 / std::numbers::pi, 90 - p.zenithDeg, 1e-9);
    EXPECT_LT(d.y, 0);  // azimuth 194°: south, slightly west
    EXPECT_LT(d.x, 0);
}

TEST(CivilTime, ParsingAndErrors) {
    const CivilTime t = parseIso8601("2024-02-29T23:59:59.5+05:30");
    EXPECT_EQ(t.offsetMinutes, 330);
    EXPECT_DOUBLE_EQ(t.second, 59.5);
    EXPECT_NEAR(julianDay(parseIso8601("2000-01-01T12:00:00Z")), 2451545.0, 1e-9);
    EXPECT_EQ(formatIso8601(julianDay(parseIso8601("2024-02-29T23:59:59Z")), 120),
              "2024-03-01T01:59:59+02:00");
    auto msg = [](const char* s) {
        try {
            parseIso8601(s);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(msg("2023-02-29T12:00:00Z"),
              "'2023-02-29T12:00:00Z': day 29 does not exist in that month");
    EXPECT_EQ(
        msg("2026-06-21 08:30"),
        "'2026-06-21 08:30': give the UTC offset (Z or +hh:mm): local time alone is ambiguous");
    EXPECT_EQ(msg("noon"),
              "'noon' is not an ISO 8601 time (expected e.g. 2026-06-21T08:30:00+02:00)");
    EXPECT_EQ(msg("2026-13-01T00:00:00Z"), "'2026-13-01T00:00:00Z': month must be 01..12");
}

TEST(Spa, InvalidSiteNamesTheField) {
    Site s;
    s.latitudeDeg = 91;
    try {
        solarPosition(2451545.0, s);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("latitude: 91", 0), 0u) << e.what();
    }
}

TEST(Daylight, KastenYoungAirMassMatchesTabulatedValues) {
    // Computed from the published formula.
    EXPECT_NEAR(airMassKastenYoung(0), 0.9997, 1e-4);
    EXPECT_NEAR(airMassKastenYoung(30), 1.1540, 1e-4);
    EXPECT_NEAR(airMassKastenYoung(60), 1.9943, 1e-4);
    EXPECT_NEAR(airMassKastenYoung(80), 5.586, 1e-3);
    EXPECT_NEAR(airMassKastenYoung(90), 37.92, 0.01);
}

TEST(Daylight, ClearSkySunAtTheZenithIsAbout1point5e9CandelaPerSquareMetre) {
    const double e = directNormalIlluminance(0, 1013.25, 172, 2.5, SkyCondition::Clear);
    const double a = 0.5 * 0.533 * std::numbers::pi / 180;
    const double L = e / (std::numbers::pi * std::sin(a) * std::sin(a));
    EXPECT_GT(L, 1.4e9);
    EXPECT_LT(L, 1.7e9);
    EXPECT_EQ(directNormalIlluminance(95, 1013.25, 172, 2.5, SkyCondition::Clear), 0.0);
    EXPECT_EQ(directNormalIlluminance(30, 1013.25, 172, 2.5, SkyCondition::Overcast), 0.0);
    // More air, less beam.
    EXPECT_LT(directNormalIlluminance(70, 1013.25, 172, 2.5, SkyCondition::Clear), 0.8 * e);
    // IES design values: overcast at 30° altitude 0.3 + 21 * 0.5 klx.
    EXPECT_NEAR(diffuseHorizontalIlluminance(30, SkyCondition::Overcast), 10800.0, 1e-6);
    EXPECT_EQ(diffuseHorizontalIlluminance(-2, SkyCondition::Clear), 0.0);
}

TEST(CieSky, ZenithToHorizontalRatiosMatchTheRegressionValues) {
    // ISO 15469 (180 x 360 midpoint quadrature, +-1e-4).
    EXPECT_NEAR(cieZenithToHorizontal(1, 30), 0.4082, 2e-4);
    EXPECT_NEAR(cieZenithToHorizontal(5, 50), 1 / std::numbers::pi, 2e-4);
    EXPECT_NEAR(cieZenithToHorizontal(12, 30), 0.1564, 2e-4);
    EXPECT_NEAR(cieZenithToHorizontal(12, 70), 0.4449, 2e-4);
    EXPECT_NEAR(cieZenithToHorizontal(7, 10), 0.2557, 2e-4);
    EXPECT_NEAR(cieZenithToHorizontal(15, 90), 1.2506, 5e-4);
}

TEST(CieSky, OvercastIsThreeTimesBrighterAtTheZenithThanAtTheHorizon) {
    // Type 1 = Moon–Spencer overcast: L(horizon) / L(zenith) = 1/3 for any sun position.
    const CieSkyParameters p = cieSkyParameters(1);
    const Vec3d sun = normalize(Vec3d{0.3, 0.4, 0.8});
    EXPECT_NEAR(cieRelativeLuminance(p, {1e-9, 1, 1e-7}, sun), 1.0 / 3.0, 2e-3);
    EXPECT_NEAR(cieRelativeLuminance(p, {0, 0, 1}, sun), 1.0, 1e-12);
    EXPECT_EQ(cieRelativeLuminance(p, {0, 0, -1}, sun), 0.0);
}

TEST(CieSky, ImageIsScaledToTheDiffuseHorizontalIlluminance) {
    const ImageRgb img = makeCieSkyImage(12, normalize(Vec3d{0.5, -0.3, 0.6}), 15000.0, 256, 128);
    double e = 0;
    for (int y = 0; y < img.height; ++y) {
        const double c0 = std::cos(std::numbers::pi * y / img.height),
                     c1 = std::cos(std::numbers::pi * (y + 1) / img.height);
        for (int x = 0; x < img.width; ++x)
            e += img.at(x, y).luminance() * 0.5 *
                 (std::max(0.0, c0) * std::max(0.0, c0) - std::max(0.0, c1) * std::max(0.0, c1)) *
                 2 * std::numbers::pi / img.width;
    }
    EXPECT_NEAR(e, 15000.0, 1.0);
    EXPECT_THROW(makeCieSkyImage(16, {0, 0, 1}, 1000), InputError);
}

TEST(SiteFrame, EastNorthUpRoundTripAndScale) {
    const SiteFrame f({48.137, 11.575, 520});
    // One arc-minute of latitude is about 1852 m (the nautical mile) near 48°: WGS84 gives 1853.3
    // m.
    const Vec3d n = f.toEnu({48.137 + 1.0 / 60, 11.575, 520});
    EXPECT_NEAR(n.x, 0.0, 1e-6);
    EXPECT_NEAR(n.y, 1853.3, 0.5);
    EXPECT_LT(n.z, 0.0);  // the Earth curves away: about -0.27 m
    const Geodetic g = f.toGeodetic({500, -250, 10});
    const Vec3d back = f.toEnu(g);
    EXPECT_NEAR(back.x, 500, 1e-6);
    EXPECT_NEAR(back.y, -250, 1e-6);
    EXPECT_NEAR(back.z, 10, 1e-6);
}

TEST(SiteFrame, GeodesicDistanceAndRouteHeadings) {
    // GeographicLib's documented example: JFK (40.6, -73.8) to LHR (51.6, -0.5) is 5551.76 km.
    EXPECT_NEAR(geodesicDistanceM({40.6, -73.8, 0}, {51.6, -0.5, 0}), 5551.76e3, 20.0);
    // Due north, then due east along a parallel (great circles bend north of the parallel).
    const auto h = routeHeadingsDeg({{48.0, 11.0, 0}, {48.01, 11.0, 0}, {48.01, 11.01, 0}});
    ASSERT_EQ(h.size(), 3u);
    EXPECT_NEAR(h[0], 0.0, 1e-6);
    EXPECT_NEAR(h[1], 90.0, 0.01);
    EXPECT_NEAR(h[2], 90.0, 0.01);
    EXPECT_THROW(routeHeadingsDeg({{48, 11, 0}}), InputError);
    EXPECT_THROW(routeHeadingsDeg({{48, 11, 0}, {48, 11, 0}}), InputError);
}

TEST(Spa, ExtraRegressionValuesMidnightSunPolarNightAntarcticaSydney) {
    // Computed with the NREL SPA reference code (Reda & Andreas 2008), P = 1013.25 mbar,
    // refraction 0.5667°. Tolerance: the algorithm's stated accuracy, 0.0003°.
    struct Row {
        const char* time;
        double lat, lon, elev, temp, e0, zenith, azimuth;
    };
    const Row rows[] = {
        {"2020-06-21T00:00:00Z", 78.216667, 15.633333, 0, 5, 12.033716, 77.888832, 14.223603},
        {"2020-12-21T11:00:00Z", 78.216667, 15.633333, 0, -10, -11.658090, 101.658090, 180.995850},
        // McMurdo: the table does not give the temperature its refraction used (the zenith
        // implies about -5 °C), so only the refraction-free values are compared.
        {"2020-12-21T00:00:00Z", -77.846323, 166.668235, 24, std::nan(""), 35.248215, std::nan(""),
         14.464107},
        {"2021-01-15T12:00:00+11:00", -33.8688, 151.2093, 0, 12, 70.882149, 19.112280, 52.284154},
        {"2021-07-15T12:00:00+10:00", -33.8688, 151.2093, 0, 12, 34.622491, 55.353470, 0.323145},
    };
    for (const Row& r : rows) {
        Site s;
        s.latitudeDeg = r.lat;
        s.longitudeDeg = r.lon;
        s.elevationM = r.elev;
        s.temperatureC = std::isnan(r.temp) ? 12 : r.temp;
        s.pressureMbar = 1013.25;
        s.deltaTS = 69.3;
        const SolarPosition p = solarPosition(julianDay(parseIso8601(r.time)), s);
        EXPECT_NEAR(p.trueElevationDeg, r.e0, 3e-4) << r.time;
        if (!std::isnan(r.zenith)) {
            EXPECT_NEAR(p.zenithDeg, r.zenith, 3e-4) << r.time;
        }
        EXPECT_NEAR(p.azimuthDeg, r.azimuth, 3e-4) << r.time;
    }
}
