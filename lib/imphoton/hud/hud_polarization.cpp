#include "imphoton/hud/hud_polarization.h"

#include <numbers>

namespace imphoton::hud {

namespace {

using polarization::Mueller;

Mueller sum(const Mueller& a, const Mueller& b) {
    Mueller m;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) m.m[i][j] = a.m[i][j] + b.m[i][j];
    return m;
}

Vec3d householder(Vec3d v, Vec3d n) {
    return v - n * (2 * dot(v, n));
}

}  // namespace

WindshieldImages windshieldImages(const HudParams& p, double cosI) {
    WindshieldImages w;
    cosI = std::abs(cosI);
    if (p.windshieldModel == "coated") {
        w.inner = polarization::mirrorDiattenuator(p.combinerReflectance, p.combinerReflectance);
        return w;
    }
    const double n = p.windshieldIor;
    const double sinT = std::sqrt(std::max(0.0, 1 - cosI * cosI)) / n;
    const double cosT = std::sqrt(1 - sinT * sinT);
    w.inner = polarization::fresnelReflection(cosI, n);
    const Mueller in = polarization::fresnelTransmission(cosI, n);
    const Mueller out = polarization::fresnelTransmission(cosT, 1 / n);
    const Mueller outer = polarization::fresnelReflection(cosT, 1 / n);
    // The ghosts: in, (film,) the outer surface, (film,) then k - 1 round trips inner -> outer
    // before leaving; the inner surface reflects inside the glass as the outer one does.
    const Mueller pass = p.pFilmReflectance > 0
                             ? polarization::diattenuator(1, 1 - p.pFilmReflectance)
                             : Mueller::identity();
    const Mueller roundTrip = pass * outer * pass * outer;
    Mueller inside = pass * outer * pass * in;
    w.ghost = out * inside;
    for (int k = 1; k < 8; ++k) {  // R_s^16 < 1e-10: the rest is nothing
        inside = roundTrip * inside;
        w.furtherGhosts = sum(w.furtherGhosts, out * inside);
    }
    if (p.pFilmReflectance > 0)
        w.film = out * polarization::mirrorDiattenuator(0, p.pFilmReflectance) * in;
    return w;
}

StateFactor stateChainFactor(const HudParams& p, double cosI, double analyzerAngle) {
    const WindshieldImages w = windshieldImages(p, cosI);
    const polarization::Stokes in =
        p.pguPolarized
            ? polarization::Stokes::linear(1, p.pguPolarizationDeg * std::numbers::pi / 180)
            : polarization::Stokes::unpolarized(1);
    const Mueller eye = std::isnan(analyzerAngle)
                            ? Mueller::identity()
                            : polarization::linearPolarizer(
                                  analyzerAngle, p.sunglassesTransmittance, p.sunglassesExtinction);
    const double mirrors = p.concaveReflectance * p.foldReflectance;
    StateFactor f;
    f.primary = mirrors * (eye * (sum(w.inner, w.film) * in))[0];
    f.ghost = mirrors * (eye * (w.ghost * in))[0];
    f.furtherGhosts = mirrors * (eye * (w.furtherGhosts * in))[0];
    return f;
}

double renderedChainFactor(const HudParams& p, double cosI, double analyzerAngle) {
    return hudIsPolarized(p) ? stateChainFactor(p, cosI, analyzerAngle).total()
                             : chainFactor(p, cosI);
}

double unpolarizedChainFactor(const HudParams& p, double cosI) {
    HudParams q = p;
    q.pguPolarized = false;
    q.sunglasses = false;
    return renderedChainFactor(q, cosI);
}

double linearStateChainFactor(const HudParams& p, double cosI, double degFromS) {
    HudParams q = p;
    q.pguPolarized = true;
    q.pguPolarizationDeg = degFromS;
    return stateChainFactor(q, cosI).total();
}

double sunglassesAngle(const HudParams& p, Vec3d toEye, Vec3d n) {
    if (!p.sunglasses) return NAN;
    const Vec3d a = p.sunglassesAxis - toEye * dot(p.sunglassesAxis, toEye);
    Vec3d s = cross(toEye, n);
    if (dot(a, a) < 1e-12 || dot(s, s) < 1e-18) return NAN;
    s = normalize(s);
    return polarization::basisAngle(s, normalize(a), toEye);
}

double sunglassesUnpolarizedTransmittance(const HudParams& p) {
    if (!p.sunglasses) return 1;
    return polarization::linearPolarizer(0, p.sunglassesTransmittance, p.sunglassesExtinction)(0,
                                                                                               0);
}

double sunglassesReflexFactor(const HudParams& p, const HudOptics& o) {
    if (!p.sunglasses) return 1;
    HudParams u = p;
    u.pguPolarized = false;
    const double cosI = std::cos(o.incidenceDeg * std::numbers::pi / 180);
    const double bare = stateChainFactor(u, cosI).total();
    const double through =
        stateChainFactor(u, cosI, sunglassesAngle(p, o.viewDir * -1.0, o.windshieldNormal)).total();
    return bare > 0 ? through / bare : 1;
}

Vec3d pguPolarizationAxis(const HudOptics& o, const HudParams& p) {
    const auto c = traceChain(o, o.eyeCentre, o.viewDir);
    if (!c) return {0, 0, 1};
    // The light's direction arriving at the windshield and its s/p basis there.
    const Vec3d w = normalize(c->onWindshield - c->onConcave);
    const Vec3d s = normalize(cross(w, o.windshieldNormal));
    const Vec3d pp = cross(w, s);
    const double psi = p.pguPolarizationDeg * std::numbers::pi / 180;
    Vec3d e = s * std::cos(psi) + pp * std::sin(psi);
    e = householder(e, concaveNormalAt(o, c->onConcave));
    e = householder(e, o.fold.normal());
    return normalize(e);
}

}  // namespace imphoton::hud
