#pragma once
// Stokes vectors with their reference frame: the polarization state of light travelling along
// a direction w, described in a basis (x, y) perpendicular to it with y = w × x (so (x, y, w)
// is right-handed). S0 is the intensity (radiance, here), S1 > 0 favours E along x, S2 > 0
// along (x + y)/√2, and S3 > 0 is circular light whose E rotates from x towards y (right-handed
// about the direction of travel). A frame is carried along a path by expressing each vector in
// the basis each optical element works in (a surface's s/p basis, a polarizer's axis) through
// rotateBasis, and back. Conventions as in Chipman, Lam & Young, "Polarized Light and Optical
// Systems" (CRC 2018), ch. 6, with Born & Wolf's sign of the p amplitude (mueller.h).
#include <array>
#include <cmath>

#include "imphoton/core/vec.h"

namespace imphoton::polarization {

struct Stokes {
    std::array<double, 4> s{0, 0, 0, 0};
    double& operator[](int i) { return s[static_cast<size_t>(i)]; }
    double operator[](int i) const { return s[static_cast<size_t>(i)]; }

    static Stokes unpolarized(double intensity) { return {{intensity, 0, 0, 0}}; }
    /// Fully linearly polarized along the basis angle `angle` (radians, from x towards y).
    static Stokes linear(double intensity, double angle) {
        return {{intensity, intensity * std::cos(2 * angle), intensity * std::sin(2 * angle), 0}};
    }
    /// Degree of polarization, 0 (unpolarized) .. 1 (fully polarized).
    double degree() const {
        return s[0] > 0 ? std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]) / s[0] : 0;
    }
};

/// The same light described in the basis turned by `angle` (radians, from x towards y) about
/// the direction of travel: x' = x cos + y sin. Intensity and circular part are unchanged.
inline Stokes rotateBasis(const Stokes& v, double angle) {
    const double c = std::cos(2 * angle), s = std::sin(2 * angle);
    return {{v[0], c * v[1] + s * v[2], -s * v[1] + c * v[2], v[3]}};
}

/// The angle (radians) from reference direction `from` to `to`, both perpendicular to the
/// travel direction w: the argument rotateBasis needs to go from one basis to the other.
inline double basisAngle(Vec3d from, Vec3d to, Vec3d w) {
    return std::atan2(dot(cross(from, to), w), dot(from, to));
}

/// cos 2α and sin 2α of basisAngle for unit `from` and `to`, without trigonometry (the double
/// angle from the cosine and sine themselves); (1, 0) when `from` is zero (no frame yet).
struct DoubleAngle {
    double c2 = 1, s2 = 0;
};
inline DoubleAngle basisDoubleAngle(Vec3d from, Vec3d to, Vec3d w) {
    const double c = dot(from, to), s = dot(cross(from, to), w);
    const double n2 = c * c + s * s;
    if (!(n2 > 0)) return {};
    return {(c * c - s * s) / n2, 2 * s * c / n2};
}
/// rotateBasis by the angle whose double is given.
inline Stokes rotateBasis(const Stokes& v, DoubleAngle a) {
    return {{v[0], a.c2 * v[1] + a.s2 * v[2], -a.s2 * v[1] + a.c2 * v[2], v[3]}};
}

}  // namespace imphoton::polarization
