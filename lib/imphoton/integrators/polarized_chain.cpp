#include "imphoton/integrators/polarized_chain.h"

#include <cmath>

#include "imphoton/polarization/mueller.h"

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

// The glass: light comes from dOut's side (for a reflection, the camera's side) to the
// camera's side. n is the outward normal: the camera ray enters when it runs against it.
Mueller dielectric(const Material& m, Vec3d n, Vec3d dIn, Vec3d dOut, bool transmission) {
    const double ior = m.ior;
    const bool cameraOutside = dot(dIn, n) < 0;
    const double nCamera = cameraOutside ? 1 : ior, nFar = cameraOutside ? ior : 1;
    if (!transmission)
        return relative(polarization::fresnelReflection(std::abs(dot(dIn, n)), nFar / nCamera));
    return relative(polarization::fresnelTransmission(std::abs(dot(dOut, n)), nCamera / nFar));
}

}  // namespace

void PolarizedChain::startChain(const Scene& scene, Vec3 d) {
    const Vec3d w = toDouble(d) * -1.0;  // the light's direction, towards the eye
    const Vec3d a = toDouble(scene.analyzerAxis());
    const Vec3d aPerp = a - w * dot(a, w);
    if (dot(aPerp, aPerp) > 1e-12) {
        x = normalize(aPerp);
        const Mueller p = polarization::linearPolarizer(0, scene.analyzerTransmittance(),
                                                        scene.analyzerExtinction());
        row = {p(0, 0), p(0, 1), p(0, 2), p(0, 3)};
    } else {
        x = anyPerpendicular(w);
        row = {1, 0, 0, 0};
    }
}

void PolarizedChain::deltaEvent(const Material& m, Vec3 n3, Vec3 dIn3, Vec3 dOut3,
                                bool transmission) {
    const Vec3d n = toDouble(n3), dIn = toDouble(dIn3), dOut = toDouble(dOut3);
    const Vec3d wLeave = dIn * -1.0;  // the light leaving the event towards the eye
    Vec3d s = cross(dIn, n);
    s = dot(s, s) > 1e-18 ? normalize(s) : x;  // normal incidence: any s
    Mueller e = Mueller::identity();
    if (m.type == MaterialType::Dielectric)
        e = dielectric(m, n, dIn, dOut, transmission);
    else if (!transmission)
        e = polarization::idealMirror();  // mirrors and coatings: handedness reversed
    row = times(times(row, polarization::rotator(polarization::basisAngle(s, x, wLeave))), e);
    x = s;
}

double PolarizedChain::emitted(const Material& m, Vec3 dIn3) const {
    if (!m.isPolarizedEmitter()) return row[0];
    const Vec3d w = toDouble(dIn3) * -1.0;
    const Vec3d a = toDouble(m.polarizationAxis);
    const Vec3d aPerp = a - w * dot(a, w);
    if (dot(aPerp, aPerp) < 1e-12) return row[0];  // E along the ray: no preferred axis
    const polarization::Stokes se{{1, m.polarizationDegree, 0, 0}};
    const polarization::Stokes sx =
        polarization::rotateBasis(se, polarization::basisAngle(normalize(aPerp), x, w));
    return row[0] * sx[0] + row[1] * sx[1] + row[2] * sx[2] + row[3] * sx[3];
}

}  // namespace imphoton
