#include "imphoton/integrators/polarized_chain.h"

#include <cmath>

namespace imphoton {

namespace {

using polarization::Mueller;

Vec3d anyPerpendicular(Vec3d w) {
    const Vec3d t = std::abs(w.x) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
    return normalize(cross(w, t));
}

std::array<double, 4> times(const std::array<double, 4>& r, const Mueller& m) {
    std::array<double, 4> o{};
    for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
            o[static_cast<size_t>(j)] += r[static_cast<size_t>(k)] * m(k, j);
    return o;
}

// Relative to the unpolarized factor the throughput carries.
Mueller relative(Mueller m) {
    const double m00 = m(0, 0);
    if (!(m00 > 0)) return Mueller{};
    for (auto& r : m.m)
        for (double& v : r) v /= m00;
    return m;
}

// The glass: n_near is the index on the side the light comes from.
Mueller dielectric(const Material& m, Vec3d n, Vec3d lightIn, bool transmission) {
    const double ior = m.ior;
    const bool fromOutside = dot(lightIn, n) < 0;
    const double eta = fromOutside ? ior : 1 / ior;  // n_far / n_near
    const double cosI = std::abs(dot(lightIn, n));
    return relative(transmission ? polarization::fresnelTransmission(cosI, eta)
                                 : polarization::fresnelReflection(cosI, eta));
}

// The unit vector along a polarization axis projected across the ray w, or nothing when the
// axis lies along the ray.
std::optional<Vec3d> across(Vec3 axis, Vec3d w) {
    const Vec3d a = toDouble(axis);
    const Vec3d p = a - w * dot(a, w);
    if (dot(p, p) < 1e-12) return std::nullopt;
    return normalize(p);
}

// Whether a delta event that turns direction dIn into dOut at a surface of normal n
// transmits: both run against the normal, or both with it.
bool crosses(Vec3 n, Vec3 dIn, Vec3 dOut) {
    return dot(dOut, n) * dot(dIn, n) > 0;
}

// The s direction of an event; at normal incidence any, best the current frame's.
Vec3d sOf(Vec3d ray, Vec3d n, Vec3d frame) {
    const Vec3d s = cross(ray, n);
    if (dot(s, s) > 1e-18) return normalize(s);
    return dot(frame, frame) > 0 ? frame : anyPerpendicular(ray);
}

// The Mueller matrix of a delta event at a surface of material m with unit normal n (either
// side), for light arriving along lightIn and reflected or transmitted, in the s/p basis with
// s (unit, perpendicular to the plane of incidence), relative to its unpolarized factor.
Mueller deltaEventMueller(const Material& m, Vec3d n, Vec3d lightIn, bool transmission, Vec3d s) {
    switch (m.type) {
        case MaterialType::Dielectric:
            return dielectric(m, n, lightIn, transmission);
        case MaterialType::Polarizer: {
            const auto a = across(m.polarizationAxis, lightIn);
            if (!a || !transmission) return Mueller::identity();
            return relative(polarization::linearPolarizer(polarization::basisAngle(s, *a, lightIn),
                                                          1, m.extinctionRatio));
        }
        case MaterialType::Coated:
            if (m.hasSP())
                return relative(
                    transmission
                        ? polarization::diattenuator(m.transmittanceS, m.transmittanceP)
                        : polarization::mirrorDiattenuator(m.reflectanceS, m.reflectanceP));
            [[fallthrough]];
        default:
            // Mirrors and unpolarizing coatings: a reflection reverses the handedness.
            return transmission ? Mueller::identity() : polarization::idealMirror();
    }
}

}  // namespace

void PolarizedChain::startChain(const Scene& scene, Vec3 d, bool analyzer) {
    const Vec3d w = toDouble(d) * -1.0;  // the light's direction, towards the eye
    const auto a = analyzer ? across(scene.analyzerAxis(), w) : std::nullopt;
    if (a) {
        x = *a;
        const Mueller p = polarization::linearPolarizer(0, scene.analyzerTransmittance(),
                                                        scene.analyzerExtinction());
        row = {p(0, 0), p(0, 1), p(0, 2), p(0, 3)};
    } else {
        x = {};
        row = {1, 0, 0, 0};
    }
}

void PolarizedChain::deltaEvent(const Material& m, Vec3 n3, Vec3 dIn3, Vec3 dOut3) {
    const bool transmission = crosses(n3, dIn3, dOut3);
    const Vec3d n = toDouble(n3), dIn = toDouble(dIn3), dOut = toDouble(dOut3);
    const Vec3d wLeave = dIn * -1.0;  // the light leaving the event towards the eye
    const Vec3d s = sOf(dIn, n, x);
    const Mueller e = deltaEventMueller(m, n, dOut * -1.0, transmission, s);
    // row · R(angle from s to x): only the linear elements turn.
    const polarization::DoubleAngle a = polarization::basisDoubleAngle(s, x, wLeave);
    const std::array<double, 4> turned{row[0], a.c2 * row[1] - a.s2 * row[2],
                                       a.s2 * row[1] + a.c2 * row[2], row[3]};
    row = times(turned, e);
    x = s;
}

double PolarizedChain::emitted(const Material& m, Vec3 dIn3) const {
    if (!m.isPolarizedEmitter()) return row[0];
    const Vec3d w = toDouble(dIn3) * -1.0;
    const auto a = across(m.polarizationAxis, w);
    if (!a) return row[0];  // E along the ray: no preferred axis
    const polarization::Stokes se{{1, m.polarizationDegree, 0, 0}};
    const polarization::Stokes sx =
        polarization::rotateBasis(se, polarization::basisDoubleAngle(*a, x, w));
    return row[0] * sx[0] + row[1] * sx[1] + row[2] * sx[2] + row[3] * sx[3];
}

void PolarizedLight::start(const Scene& scene, const Material* emitter, Vec3 d3) {
    active = scene.transport().polarized;
    if (!active) return;
    const Vec3d d = toDouble(d3);
    const auto a = emitter && emitter->isPolarizedEmitter() ? across(emitter->polarizationAxis, d)
                                                            : std::nullopt;
    if (a) {
        x = *a;
        s = {{1, emitter->polarizationDegree, 0, 0}};
    } else {
        x = {};
        s = polarization::Stokes::unpolarized(1);
    }
}

void PolarizedLight::deltaEvent(const Material& m, Vec3 n3, Vec3 dIn3, Vec3 dOut3) {
    const bool transmission = crosses(n3, dIn3, dOut3);
    const Vec3d n = toDouble(n3), dIn = toDouble(dIn3);
    const Vec3d sp = sOf(dIn, n, x);
    s = deltaEventMueller(m, n, dIn, transmission, sp) *
        polarization::rotateBasis(s, polarization::basisDoubleAngle(x, sp, dIn));
    x = sp;
}

}  // namespace imphoton
