#pragma once
// Geodesy for sites and routes, through GeographicLib (used only in site_frame.cpp):
// LocalCartesian for geodetic <-> East-North-Up at a site on the WGS84 ellipsoid, and
// Geodesic for the heading of a vehicle along a route of waypoints.
#include <memory>
#include <vector>

#include "imphoton/core/vec.h"

namespace imphoton::sky {

struct Geodetic {
    double latitudeDeg = 0, longitudeDeg = 0, heightM = 0;
};

class SiteFrame {
  public:
    explicit SiteFrame(const Geodetic& origin);
    ~SiteFrame();
    SiteFrame(const SiteFrame&) = delete;
    SiteFrame& operator=(const SiteFrame&) = delete;

    /// East, North, Up in metres of a geodetic point relative to the origin.
    Vec3d toEnu(const Geodetic& p) const;
    Geodetic toGeodetic(Vec3d enu) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Heading (degrees from north, clockwise) of travel at each waypoint along the geodesics
/// joining them: at a waypoint, the direction toward the next; at the last, the direction of
/// arrival. Throws InputError for fewer than two waypoints or repeated points.
std::vector<double> routeHeadingsDeg(const std::vector<Geodetic>& waypoints);
/// Geodesic distance on WGS84 (m).
double geodesicDistanceM(const Geodetic& a, const Geodetic& b);

}  // namespace imphoton::sky
