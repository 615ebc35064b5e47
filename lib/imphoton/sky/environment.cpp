#include "imphoton/sky/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "imphoton/sky/cie_sky.h"
#include "imphoton/sky/daylight.h"

namespace imphoton::sky {

Vec3d SceneFrame::fromEnu(Vec3d d) const {
    if (!vehicle) return d;
    const double h = headingDeg * std::numbers::pi / 180.0;
    const Vec3d right{std::cos(h), -std::sin(h), 0}, forward{std::sin(h), std::cos(h), 0};
    return {dot(d, right), dot(d, forward), d.z};
}

EnvironmentLighting environmentLighting(const EnvironmentDesc& e) {
    const SkyCondition cond = skyConditionOfCieType(e.cieSkyType);
    const Daylight day =
        daylightAt(julianDay(e.time), dayOfYear(e.time), e.site, cond, e.turbidity);
    const SolarPosition& p = day.sun;
    const double dni = e.directNormalLx.value_or(day.directNormalLx);
    double dhi = e.diffuseHorizontalLx.value_or(day.diffuseHorizontalLx);

    EnvironmentLighting out;
    const Vec3d sunEnu = day.sunEnu;
    out.solarDirection = e.frame.fromEnu(sunEnu);
    // The top of the solar disc (0.27° above its centre) still above the horizon.
    if (dni > 0 && p.elevationDeg > -0.27) {
        out.hasSun = true;
        out.sunDirection = e.frame.fromEnu(sunEnu);
        out.sunIlluminanceLx = dni;
    }
    const double globalHorizontal = dhi + dni * std::max(0.0, sunEnu.z);
    const double groundLuminance = e.groundReflectance * globalHorizontal / std::numbers::pi;
    if (dhi > 0) {
        // The CIE distribution depends only on the sun's direction: the sky image is made in
        // the scene frame by turning the sun vector.
        out.skyImage = std::make_shared<ImageRgb>(
            makeCieSkyImage(e.cieSkyType, e.frame.fromEnu(sunEnu), dhi, 512, 256, groundLuminance));
    } else if (!e.diffuseHorizontalLx) {
        // Twilight down to -18°, then the night sky: a uniform sky of the model's illuminance.
        const double ev = p.elevationDeg > -18 ? twilightHorizontalIlluminance(p.elevationDeg, cond,
                                                                               e.nightSkyLuminance)
                                               : std::numbers::pi * e.nightSkyLuminance;
        if (ev > 0 && e.nightSkyLuminance > 0) out.uniformSkyLuminance = ev / std::numbers::pi;
        dhi = ev;
    }
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "sun zenith %.4f deg, azimuth %.4f deg; CIE sky type %d; direct normal %.0f "
                  "lx, diffuse horizontal %.0f lx",
                  p.zenithDeg, p.azimuthDeg, e.cieSkyType, dni, dhi);
    out.summary = buf;
    return out;
}

}  // namespace imphoton::sky
