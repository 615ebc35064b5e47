#pragma once
// Scalar helpers shared by the whole library. No fast-math anywhere: the NaN/Inf guards
// rely on std::isfinite meaning what it says.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

namespace imphoton {

inline constexpr float kPi = std::numbers::pi_v<float>;
inline constexpr float kInvPi = 1.0f / kPi;
inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

inline constexpr float degToRad(float d) {
    return d * (kPi / 180.0f);
}
inline constexpr double degToRad(double d) {
    return d * (std::numbers::pi / 180.0);
}

template <class T>
constexpr T clamp(T v, T lo, T hi) {
    return v < lo ? lo : (v > hi ? hi : v);
}
inline float safeSqrt(float x) {
    return std::sqrt(std::max(0.0f, x));
}
inline float safeAcos(float x) {
    return std::acos(clamp(x, -1.0f, 1.0f));
}
inline float sqr(float x) {
    return x * x;
}

/// sin and cos of x for |x| <= pi/4 by Cephes' minimax polynomials (max. error ~6e-8, the
/// float rounding of std::sin/std::cos there): several times cheaper than the libm calls,
/// which the concentric disk map would otherwise make at every diffuse bounce.
inline void sinCosQuarterPi(float x, float* s, float* c) {
    const float z = x * x;
    *s = x + x * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
    *c = 1.f - 0.5f * z +
         z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
}

/// gamma(n) = n eps / (1 - n eps), the floating-point error bound factor of pbrt (Higham).
inline constexpr float gammaBound(int n) {
    constexpr float eps = std::numeric_limits<float>::epsilon() * 0.5f;
    return (n * eps) / (1 - n * eps);
}

inline float nextFloatUp(float v) {
    if (std::isinf(v) && v > 0.f) return v;
    if (v == -0.f) v = 0.f;
    uint32_t ui;
    std::memcpy(&ui, &v, 4);
    ui = v >= 0 ? ui + 1 : ui - 1;
    std::memcpy(&v, &ui, 4);
    return v;
}
inline float nextFloatDown(float v) {
    if (std::isinf(v) && v < 0.f) return v;
    if (v == 0.f) v = -0.f;
    uint32_t ui;
    std::memcpy(&ui, &v, 4);
    ui = v > 0 ? ui - 1 : ui + 1;
    std::memcpy(&v, &ui, 4);
    return v;
}

/// Power heuristic (beta = 2) of Veach for two strategies with one sample each.
inline float powerHeuristic(float pdfA, float pdfB) {
    if (pdfA <= 0.f) return 0.f;
    if (std::isinf(pdfA)) return 1.f;
    const float a = pdfA * pdfA, b = pdfB * pdfB;
    return a / (a + b);
}

}  // namespace imphoton
