#include "imphoton/analysis/fisheye.h"

#include <cmath>
#include <numbers>

namespace imphoton::analysis {

FisheyeGeometry::FisheyeGeometry(Projection p, double fovDeg, int width, int height)
    : m_proj(p),
      m_thetaMax(0.5 * fovDeg * std::numbers::pi / 180.0),
      m_radiusPx(0.5 * std::min(width, height)),
      m_w(width),
      m_h(height) {}

double FisheyeGeometry::radiusOf(int x, int y, double* cx, double* cy) const {
    *cx = (x + 0.5 - 0.5 * m_w) / m_radiusPx;
    *cy = (0.5 * m_h - (y + 0.5)) / m_radiusPx;
    return std::sqrt(*cx * *cx + *cy * *cy);
}

bool FisheyeGeometry::inside(int x, int y) const {
    double cx, cy;
    return radiusOf(x, y, &cx, &cy) <= 1.0;
}

double FisheyeGeometry::theta(int x, int y) const {
    double cx, cy;
    const double r = radiusOf(x, y, &cx, &cy);
    if (m_proj == Projection::Equidistant) return r * m_thetaMax;
    return 2.0 * std::asin(std::min(1.0, r * std::sin(0.5 * m_thetaMax)));
}

Vec3d FisheyeGeometry::direction(int x, int y) const {
    double cx, cy;
    const double r = radiusOf(x, y, &cx, &cy);
    const double t = theta(x, y);
    const double c = r > 0 ? cx / r : 1.0, s = r > 0 ? cy / r : 0.0;
    return {std::sin(t) * c, std::sin(t) * s, std::cos(t)};
}

double FisheyeGeometry::solidAngle(int x, int y) const {
    const double t = theta(x, y);
    if (m_proj == Projection::Equidistant) {
        const double d = m_thetaMax / m_radiusPx;  // rad per pixel
        return d * d * (t > 1e-12 ? std::sin(t) / t : 1.0);
    }
    // Equisolid: r = 2f sin(theta/2) with the circle edge at theta_max; dOmega = dA / f².
    const double f = m_radiusPx / (2.0 * std::sin(0.5 * m_thetaMax));
    return 1.0 / (f * f);
}

}  // namespace imphoton::analysis
