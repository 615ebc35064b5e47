#pragma once
// Mueller matrices of the elements a specular chain is made of, each in its own basis:
//  - a smooth dielectric interface, reflection and transmission, in the s/p basis of the plane
//    of incidence (x = s, perpendicular to the plane; y = w × s, for the incident and for the
//    leaving ray alike), from Fresnel's complex amplitudes with Born & Wolf's sign of r_p —
//    so at normal incidence r_s = -r_p and a reflection reverses circular handedness, as a
//    mirror does; under total internal reflection both amplitudes have modulus 1 and the
//    matrix is a retarder by their phase difference (Born & Wolf §1.5.4);
//  - an ideal mirror: r_s = -1, r_p = +1, diag(1, 1, -1, -1);
//  - a linear polarizer with an axis and an extinction ratio (a sheet polarizer's two principal
//    transmittances);
//  - depolarization: what diffuse and glossy scattering do in this renderer's model (their
//    BRDFs are measured or fitted for unpolarized light, and many microfacet or subsurface
//    events mix the states).
// Transmission matrices carry the power transmittances T = 1 - R; the radiance factor 1/eta²
// of crossing an interface is the renderer's business, as it is for unpolarized light.
#include <array>

#include "imphoton/polarization/stokes.h"

namespace imphoton::polarization {

struct Mueller {
    std::array<std::array<double, 4>, 4> m{};
    static Mueller identity(double scale = 1);
    static Mueller diagonal(double a, double b, double c, double d);
    Stokes operator*(const Stokes& v) const;
    Mueller operator*(const Mueller& o) const;
    double operator()(int r, int c) const {
        return m[static_cast<size_t>(r)][static_cast<size_t>(c)];
    }
};

/// The basis rotation of rotateBasis as a matrix.
Mueller rotator(double angle);
/// An element given in a basis turned by `angle` from the current one: R(-angle) M R(angle).
Mueller rotated(const Mueller& element, double angle);

/// Reflection at a smooth interface, incidence cosine cosThetaI (> 0) from the side of index
/// n_i, eta = n_t / n_i; in the s/p basis.
Mueller fresnelReflection(double cosThetaI, double eta);
/// Transmission through it (zero under total internal reflection); in the s/p basis.
Mueller fresnelTransmission(double cosThetaI, double eta);
/// The ideal mirror.
Mueller idealMirror(double reflectance = 1);
/// A coating's reflection with power reflectances Rs, Rp and a mirror's phase (r_s < 0 < r_p,
/// as the ideal mirror: handedness reversed); in the s/p basis.
Mueller mirrorDiattenuator(double Rs, double Rp);
/// Transmission with power transmittances Ts, Tp and no retardance; in the s/p basis.
Mueller diattenuator(double Ts, double Tp);
/// A linear polarizer with its transmission axis at `axisAngle` (radians from x towards y),
/// transmitting k1 of light polarized along the axis and k2 = k1 / extinctionRatio across it.
Mueller linearPolarizer(double axisAngle, double k1 = 1, double extinctionRatio = INFINITY);
/// Keeps the intensity (times `factor`), drops all polarization.
Mueller depolarizer(double factor = 1);

}  // namespace imphoton::polarization
