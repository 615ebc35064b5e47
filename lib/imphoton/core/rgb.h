#pragma once
// Linear Rec.709 RGB scaled photometrically: luminance() is cd/m² for radiance, lx for
// illuminance, lm for flux, cd for intensity (docs/architecture.md, "Units").
#include <cmath>

#include "imphoton/core/math.h"

namespace imphoton {

struct Rgb {
    float r = 0, g = 0, b = 0;
    constexpr Rgb() = default;
    constexpr explicit Rgb(float v) : r(v), g(v), b(v) {}
    constexpr Rgb(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}

    /// Rec.709 / sRGB (D65) luminance weights.
    constexpr float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
    constexpr float maxComponent() const { return std::max(r, std::max(g, b)); }
    constexpr bool isBlack() const { return r == 0.f && g == 0.f && b == 0.f; }
    bool isFinite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
    constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }

    constexpr Rgb& operator+=(const Rgb& o) {
        r += o.r, g += o.g, b += o.b;
        return *this;
    }
    constexpr Rgb& operator*=(const Rgb& o) {
        r *= o.r, g *= o.g, b *= o.b;
        return *this;
    }
    constexpr Rgb& operator*=(float s) {
        r *= s, g *= s, b *= s;
        return *this;
    }
};

constexpr Rgb operator+(Rgb a, Rgb b) {
    return {a.r + b.r, a.g + b.g, a.b + b.b};
}
constexpr Rgb operator-(Rgb a, Rgb b) {
    return {a.r - b.r, a.g - b.g, a.b - b.b};
}
constexpr Rgb operator*(Rgb a, Rgb b) {
    return {a.r * b.r, a.g * b.g, a.b * b.b};
}
constexpr Rgb operator*(Rgb a, float s) {
    return {a.r * s, a.g * s, a.b * s};
}
constexpr Rgb operator*(float s, Rgb a) {
    return {a.r * s, a.g * s, a.b * s};
}
constexpr Rgb operator/(Rgb a, float s) {
    return a * (1.0f / s);
}

/// sRGB transfer function (IEC 61966-2-1), for 8-bit textures and previews.
inline float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
inline float linearToSrgb(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace imphoton
