#include "imphoton/sky/solar_position.h"

#include <cmath>
#include <numbers>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/core/math.h"
#include "imphoton/sky/spa_tables.h"

namespace imphoton::sky {

namespace {

double rad(double d) {
    return d * kRadPerDeg;
}
double deg(double r) {
    return r / kRadPerDeg;
}
double wrap360(double d) {
    d = std::fmod(d, 360.0);
    return d < 0 ? d + 360.0 : d;
}
double wrap01(double f) {
    f -= std::floor(f);
    return f;
}

template <size_t N>
double sumTerms(const std::array<spa::Term, N>& t, double jme) {
    double s = 0;
    for (const auto& r : t) s += r.a * std::cos(r.b + r.c * jme);
    return s;
}

// Eq. 9-11: Earth heliocentric longitude, latitude (degrees) and radius vector (AU).
double heliocentricLongitude(double jme) {
    const double l =
        (sumTerms(spa::kL0, jme) + sumTerms(spa::kL1, jme) * jme +
         sumTerms(spa::kL2, jme) * jme * jme + sumTerms(spa::kL3, jme) * std::pow(jme, 3) +
         sumTerms(spa::kL4, jme) * std::pow(jme, 4) + sumTerms(spa::kL5, jme) * std::pow(jme, 5)) /
        1e8;
    return wrap360(deg(l));
}
double heliocentricLatitude(double jme) {
    return deg((sumTerms(spa::kB0, jme) + sumTerms(spa::kB1, jme) * jme) / 1e8);
}
double radiusVector(double jme) {
    return (sumTerms(spa::kR0, jme) + sumTerms(spa::kR1, jme) * jme +
            sumTerms(spa::kR2, jme) * jme * jme + sumTerms(spa::kR3, jme) * std::pow(jme, 3) +
            sumTerms(spa::kR4, jme) * std::pow(jme, 4)) /
           1e8;
}

struct Geocentric {
    double alpha, delta;  // right ascension and declination (deg)
    double nu;            // apparent sidereal time at Greenwich (deg)
    double R, L, B, dpsi, deps, eps, eot;
};

// Steps 3.1–3.8 of the paper: everything that does not depend on the observer.
Geocentric geocentric(double jd, double deltaT) {
    const double jde = jd + deltaT / 86400.0;
    const double jc = (jd - 2451545.0) / 36525.0, jce = (jde - 2451545.0) / 36525.0,
                 jme = jce / 10.0;
    Geocentric g;
    g.L = heliocentricLongitude(jme);
    g.B = heliocentricLatitude(jme);
    g.R = radiusVector(jme);
    const double theta = wrap360(g.L + 180.0), beta = -g.B;
    // Eq. 15-19: fundamental arguments of the nutation.
    const double x[5] = {
        297.85036 + 445267.111480 * jce - 0.0019142 * jce * jce + jce * jce * jce / 189474.0,
        357.52772 + 35999.050340 * jce - 0.0001603 * jce * jce - jce * jce * jce / 300000.0,
        134.96298 + 477198.867398 * jce + 0.0086972 * jce * jce + jce * jce * jce / 56250.0,
        93.27191 + 483202.017538 * jce - 0.0036825 * jce * jce + jce * jce * jce / 327270.0,
        125.04452 - 1934.136261 * jce + 0.0020708 * jce * jce + jce * jce * jce / 450000.0};
    double dpsi = 0, deps = 0;
    for (const auto& t : spa::kNutation) {
        double arg = 0;
        for (int k = 0; k < 5; ++k) arg += x[k] * t.y[k];
        arg = rad(arg);
        dpsi += (t.a + t.b * jce) * std::sin(arg);
        deps += (t.c + t.d * jce) * std::cos(arg);
    }
    g.dpsi = dpsi / 36000000.0;  // 0.0001 arcsec -> degrees
    g.deps = deps / 36000000.0;
    // Eq. 24: mean obliquity (Laskar), arcsec; U = JME / 10.
    const double u = jme / 10.0;
    static const double c[11] = {84381.448, -4680.93, -1.55, 1999.25, -51.38, -249.67,
                                 -39.05,    7.12,     27.87, 5.79,    2.45};
    double eps0 = 0, up = 1;
    for (double ci : c) eps0 += ci * up, up *= u;
    g.eps = eps0 / 3600.0 + g.deps;
    const double dtau = -20.4898 / (3600.0 * g.R);
    const double lambda = theta + g.dpsi + dtau;
    const double nu0 = wrap360(280.46061837 + 360.98564736629 * (jd - 2451545.0) +
                               0.000387933 * jc * jc - jc * jc * jc / 38710000.0);
    g.nu = nu0 + g.dpsi * std::cos(rad(g.eps));
    const double l = rad(lambda), e = rad(g.eps), b = rad(beta);
    g.alpha = wrap360(
        deg(std::atan2(std::sin(l) * std::cos(e) - std::tan(b) * std::sin(e), std::cos(l))));
    g.delta = deg(std::asin(std::sin(b) * std::cos(e) + std::cos(b) * std::sin(e) * std::sin(l)));
    // Equation of time (appendix A.1), minutes.
    const double m = wrap360(280.4664567 + 360007.6982779 * jme + 0.03032028 * jme * jme +
                             std::pow(jme, 3) / 49931.0 - std::pow(jme, 4) / 15300.0 -
                             std::pow(jme, 5) / 2000000.0);
    double eotDeg = m - 0.0057183 - g.alpha + g.dpsi * std::cos(e);
    eotDeg = std::fmod(eotDeg, 360.0);
    if (eotDeg > 180) eotDeg -= 360;
    if (eotDeg < -180) eotDeg += 360;
    g.eot = 4.0 * eotDeg;
    return g;
}

}  // namespace

void validateSite(const Site& s) {
    auto bad = [](const std::string& field, double v, const std::string& range) {
        throw InputError(field + ": " + std::to_string(v) + " is outside " + range);
    };
    if (!(std::fabs(s.latitudeDeg) <= 90)) bad("latitude", s.latitudeDeg, "[-90, 90] degrees");
    if (!(std::fabs(s.longitudeDeg) <= 180))
        bad("longitude", s.longitudeDeg, "[-180, 180] degrees");
    if (!(s.elevationM >= -6500000)) bad("elevation", s.elevationM, "[-6500000, inf) m");
    if (!(s.pressureMbar >= 0 && s.pressureMbar <= 5000))
        bad("pressure", s.pressureMbar, "[0, 5000] mbar");
    if (!(s.temperatureC > -273 && s.temperatureC <= 6000))
        bad("temperature", s.temperatureC, "(-273, 6000] C");
    if (!(std::fabs(s.deltaTS) <= 8000)) bad("delta_t", s.deltaTS, "[-8000, 8000] s");
    if (!(std::fabs(s.atmosRefractDeg) <= 5))
        bad("atmos_refract", s.atmosRefractDeg, "[-5, 5] degrees");
}

Vec3d SolarPosition::directionEnu() const {
    const double e = rad(elevationDeg), a = rad(azimuthDeg);
    return {std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e)};
}

SolarPosition solarPosition(double jd, const Site& site) {
    validateSite(site);
    const Geocentric g = geocentric(jd, site.deltaTS);
    SolarPosition p;
    p.julianDay = jd;
    p.heliocentricLongitudeDeg = g.L;
    p.heliocentricLatitudeDeg = g.B;
    p.earthSunDistanceAu = g.R;
    p.nutationLongitudeDeg = g.dpsi;
    p.nutationObliquityDeg = g.deps;
    p.trueObliquityDeg = g.eps;
    p.equationOfTimeMin = g.eot;
    const double H = wrap360(g.nu + site.longitudeDeg - g.alpha);
    p.hourAngleDeg = H;
    // Eq. 33-40: topocentric (parallax) corrections.
    const double phi = rad(site.latitudeDeg);
    const double xi = rad(8.794 / (3600.0 * g.R));
    const double u = std::atan(0.99664719 * std::tan(phi));
    const double x = std::cos(u) + site.elevationM / 6378140.0 * std::cos(phi);
    const double y = 0.99664719 * std::sin(u) + site.elevationM / 6378140.0 * std::sin(phi);
    const double d = rad(g.delta), h = rad(H);
    const double dAlpha =
        std::atan2(-x * std::sin(xi) * std::sin(h), std::cos(d) - x * std::sin(xi) * std::cos(h));
    const double dPrime = std::atan2((std::sin(d) - y * std::sin(xi)) * std::cos(dAlpha),
                                     std::cos(d) - x * std::sin(xi) * std::cos(h));
    const double hPrime = h - dAlpha;
    p.declinationDeg = deg(dPrime);
    // Eq. 41-46: elevation, refraction, zenith, azimuth.
    const double e0 = deg(std::asin(std::sin(phi) * std::sin(dPrime) +
                                    std::cos(phi) * std::cos(dPrime) * std::cos(hPrime)));
    double de = 0;
    if (e0 >= -(0.26667 + site.atmosRefractDeg))
        de = (site.pressureMbar / 1010.0) * (283.0 / (273.0 + site.temperatureC)) * 1.02 /
             (60.0 * std::tan(rad(e0 + 10.3 / (e0 + 5.11))));
    p.trueElevationDeg = e0;
    p.elevationDeg = e0 + de;
    p.zenithDeg = 90.0 - p.elevationDeg;
    const double gamma = deg(std::atan2(
        std::sin(hPrime), std::cos(hPrime) * std::sin(phi) - std::tan(dPrime) * std::cos(phi)));
    p.azimuthDeg = wrap360(gamma + 180.0);
    return p;
}

RiseTransitSet riseTransitSet(const CivilTime& day, const Site& site) {
    validateSite(site);
    // 0 h UT of the local calendar date.
    const double jd0 = julianDay(day.year, day.month, day.day, 0, 0, 0.0);
    const double nu = geocentric(jd0, 0.0).nu;
    double alpha[3], delta[3];
    for (int i = 0; i < 3; ++i) {
        // 0 h TT of D-1, D, D+1: the paper evaluates these with delta T = 0 (appendix A.2).
        const Geocentric g = geocentric(jd0 + (i - 1), 0.0);
        alpha[i] = g.alpha;
        delta[i] = g.delta;
    }
    const double lat = rad(site.latitudeDeg), lon = site.longitudeDeg;
    const double h0 = -0.8333;
    double m0 = (alpha[1] - lon - nu) / 360.0;
    const double cosH0 = (std::sin(rad(h0)) - std::sin(lat) * std::sin(rad(delta[1]))) /
                         (std::cos(lat) * std::cos(rad(delta[1])));
    RiseTransitSet out;
    auto interpolate = [&](const double v[3], double n) {
        double a = v[1] - v[0], b = v[2] - v[1];
        if (std::fabs(a) >= 2.0) a = wrap01(a);
        if (std::fabs(b) >= 2.0) b = wrap01(b);
        return v[1] + n * (a + b + (b - a) * n) / 2.0;
    };
    auto localState = [&](double m, double* hOut, double* dOut, double* HOut) {
        const double nui = nu + 360.985647 * m;
        const double n = m + site.deltaTS / 86400.0;
        const double a = interpolate(alpha, n), d = interpolate(delta, n);
        double H = std::fmod(nui + lon - a, 360.0);
        if (H > 180) H -= 360;
        if (H < -180) H += 360;
        *HOut = H;
        *dOut = d;
        *hOut = deg(std::asin(std::sin(lat) * std::sin(rad(d)) +
                              std::cos(lat) * std::cos(rad(d)) * std::cos(rad(H))));
    };
    // The local day starts at -offset in UT; fractions m are of the UT day of jd0, so shift
    // the transit into the local day.
    const double localStart = -day.offsetMinutes / 1440.0;
    m0 = localStart + wrap01(m0 - localStart);
    double hh, dd, H0t;
    localState(m0, &hh, &dd, &H0t);
    out.transitJd = jd0 + m0 - H0t / 360.0;
    if (std::fabs(cosH0) > 1.0) {
        // The sun stays above (cos H0 < -1) or below (> 1) the rise/set altitude all day.
        (cosH0 < -1.0 ? out.polarDay : out.polarNight) = true;
        return out;
    }
    const double H0 = deg(std::acos(cosH0));
    auto event = [&](double m) {
        double h, d, H;
        localState(m, &h, &d, &H);
        return jd0 + m + (h - h0) / (360.0 * std::cos(rad(d)) * std::cos(lat) * std::sin(rad(H)));
    };
    out.sunriseJd = event(m0 - H0 / 360.0);
    out.sunsetJd = event(m0 + H0 / 360.0);
    return out;
}

}  // namespace imphoton::sky
