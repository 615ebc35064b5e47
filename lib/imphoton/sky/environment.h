#pragma once
// The sun and sky of a site and a moment as lights for a scene: the solar position (NREL SPA,
// Reda & Andreas 2008), the clear-sky magnitudes of daylight.h, the CIE general sky (ISO
// 15469:2004) for the sky's luminance distribution, twilight down to -18° and then a uniform
// night sky. The scene's frame is East-North-Up at the site, or the vehicle's frame (X right,
// Y forward, Z up) for a heading measured from north, clockwise.
//
// What the scene file's "environment" block and the VTK sun filter describe; the scene
// builder turns the result into lights.
#include <memory>
#include <optional>
#include <string>

#include "imphoton/core/image.h"
#include "imphoton/core/vec.h"
#include "imphoton/sky/civil_time.h"
#include "imphoton/sky/site_frame.h"
#include "imphoton/sky/solar_position.h"

namespace imphoton::sky {

/// ENU at the site, or turned into a vehicle's frame.
struct SceneFrame {
    bool vehicle = false;
    double headingDeg = 0;  ///< the vehicle's heading, from north, clockwise
    /// A direction or offset given in East-North-Up, in the scene's frame.
    Vec3d fromEnu(Vec3d enu) const;
};

struct EnvironmentDesc {
    Site site;
    CivilTime time;
    int cieSkyType = 12;  ///< ISO 15469 type 1..15 (12: clear, 1: overcast)
    double turbidity = 2.5;
    double nightSkyLuminance = 1e-3;  ///< cd/m², the sky once the sun is 18° below
    double groundReflectance = 0;     ///< the sky image's lower half: rho E_global / pi
    SceneFrame frame;
    /// Measured values that replace the clear-sky model's, lx.
    std::optional<double> directNormalLx, diffuseHorizontalLx;
};

/// The lights an environment gives, in the scene frame.
struct EnvironmentLighting {
    bool hasSun = false;  ///< direct normal > 0 and the disc's top above the horizon
    Vec3d sunDirection;   ///< toward the sun
    double sunIlluminanceLx = 0;
    /// Toward the sun's centre, above the horizon or not (a study's sun angle at night).
    Vec3d solarDirection;
    /// The CIE sky (and ground below the horizon) as an equirectangular image in cd/m², when
    /// the diffuse horizontal illuminance is > 0; else null.
    std::shared_ptr<const ImageRgb> skyImage;
    /// Twilight or night: a uniform sky of this luminance (cd/m²), 0 for none.
    double uniformSkyLuminance = 0;
    /// "sun zenith ... deg, azimuth ... deg; CIE sky type N; direct normal ... lx, diffuse
    /// horizontal ... lx", for the log and the command line.
    std::string summary;
};

/// The site must be valid (sky::validateSite).
EnvironmentLighting environmentLighting(const EnvironmentDesc& e);

}  // namespace imphoton::sky
