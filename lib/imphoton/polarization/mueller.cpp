#include "imphoton/polarization/mueller.h"

#include <algorithm>
#include <complex>

namespace imphoton::polarization {

namespace {

using Complex = std::complex<double>;

// Fresnel's amplitude coefficients, Born & Wolf's signs: r_s = (n_i cos i - n_t cos t) /
// (n_i cos i + n_t cos t), r_p = (n_t cos i - n_i cos t) / (n_t cos i + n_i cos t), with n_i = 1,
// n_t = eta. Beyond the critical angle cos t is imaginary, i sqrt(sin² t - 1) (the evanescent
// wave decaying into the second medium), and |r_s| = |r_p| = 1.
struct Amplitudes {
    Complex rs, rp;
    bool total = false;
};

Amplitudes amplitudes(double cosI, double eta) {
    cosI = std::clamp(cosI, 0.0, 1.0);
    const double sin2T = (1 - cosI * cosI) / (eta * eta);
    Amplitudes a;
    if (sin2T <= 1) {
        // Real amplitudes (the common case, kept out of complex arithmetic: it is on every
        // glass event of a polarized path).
        const double cosT = std::sqrt(1 - sin2T);
        a.rs = (cosI - eta * cosT) / (cosI + eta * cosT);
        a.rp = (eta * cosI - cosT) / (eta * cosI + cosT);
        return a;
    }
    const Complex cosT(0, std::sqrt(sin2T - 1));
    a.total = true;
    a.rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    a.rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    return a;
}

Mueller fromAmplitudes(Complex rs, Complex rp) {
    const double A = std::norm(rs), B = std::norm(rp);
    const Complex x = rs * std::conj(rp);
    Mueller m;
    m.m = {{{(A + B) / 2, (A - B) / 2, 0, 0},
            {(A - B) / 2, (A + B) / 2, 0, 0},
            {0, 0, x.real(), x.imag()},
            {0, 0, -x.imag(), x.real()}}};
    return m;
}

}  // namespace

Mueller Mueller::identity(double scale) {
    return diagonal(scale, scale, scale, scale);
}

Mueller Mueller::diagonal(double a, double b, double c, double d) {
    Mueller m;
    m.m[0][0] = a, m.m[1][1] = b, m.m[2][2] = c, m.m[3][3] = d;
    return m;
}

Stokes Mueller::operator*(const Stokes& v) const {
    Stokes r;
    for (int i = 0; i < 4; ++i) {
        double sum = 0;
        for (int j = 0; j < 4; ++j) sum += (*this)(i, j) * v[j];
        r[i] = sum;
    }
    return r;
}

Mueller Mueller::operator*(const Mueller& o) const {
    Mueller r;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) {
            double sum = 0;
            for (size_t k = 0; k < 4; ++k) sum += m[i][k] * o.m[k][j];
            r.m[i][j] = sum;
        }
    return r;
}

Mueller rotator(double angle) {
    const double c = std::cos(2 * angle), s = std::sin(2 * angle);
    Mueller m;
    m.m = {{{1, 0, 0, 0}, {0, c, s, 0}, {0, -s, c, 0}, {0, 0, 0, 1}}};
    return m;
}

Mueller rotated(const Mueller& element, double angle) {
    return rotator(-angle) * element * rotator(angle);
}

Mueller fresnelReflection(double cosThetaI, double eta) {
    const Amplitudes a = amplitudes(cosThetaI, eta);
    return fromAmplitudes(a.rs, a.rp);
}

Mueller fresnelTransmission(double cosThetaI, double eta) {
    const Amplitudes a = amplitudes(cosThetaI, eta);
    if (a.total) return Mueller{};
    // Power transmittances T = 1 - R; the amplitudes t_s, t_p are real and of one sign here, so
    // the cross terms are sqrt(T_s T_p) and no retardance arises.
    const double Ts = 1 - std::norm(a.rs), Tp = 1 - std::norm(a.rp);
    const double x = std::sqrt(Ts * Tp);
    Mueller m;
    m.m = {{{(Ts + Tp) / 2, (Ts - Tp) / 2, 0, 0},
            {(Ts - Tp) / 2, (Ts + Tp) / 2, 0, 0},
            {0, 0, x, 0},
            {0, 0, 0, x}}};
    return m;
}

Mueller mirrorDiattenuator(double Rs, double Rp) {
    return fromAmplitudes(-std::sqrt(std::max(Rs, 0.0)), std::sqrt(std::max(Rp, 0.0)));
}

Mueller diattenuator(double Ts, double Tp) {
    return fromAmplitudes(std::sqrt(std::max(Ts, 0.0)), std::sqrt(std::max(Tp, 0.0)));
}

Mueller idealMirror(double reflectance) {
    return Mueller::diagonal(reflectance, reflectance, -reflectance, -reflectance);
}

Mueller linearPolarizer(double axisAngle, double k1, double extinctionRatio) {
    const double k2 = std::isinf(extinctionRatio) ? 0 : k1 / extinctionRatio;
    const double sum = (k1 + k2) / 2, diff = (k1 - k2) / 2, cross = std::sqrt(k1 * k2);
    // Along x: diag-like form; then turned to the axis.
    Mueller m;
    m.m = {{{sum, diff, 0, 0}, {diff, sum, 0, 0}, {0, 0, cross, 0}, {0, 0, 0, cross}}};
    return rotated(m, axisAngle);
}

Mueller depolarizer(double factor) {
    Mueller m;
    m.m[0][0] = factor;
    return m;
}

}  // namespace imphoton::polarization
