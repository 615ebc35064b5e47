#include "imphoton/lights/envmap.h"

#include <algorithm>
#include <cmath>

namespace imphoton {

namespace {
constexpr float kBelowOne = 0x1.fffffep-1f;  // the largest float below 1
}  // namespace

EnvMapLight::EnvMapLight(std::shared_ptr<const ImageRgb> image, float scale)
    : m_image(std::move(image)), m_scale(scale) {
    const int w = m_image->width, h = m_image->height;
    std::vector<double> weights(static_cast<size_t>(w) * h);
    double sum[3] = {0, 0, 0}, solid = 0;
    for (int y = 0; y < h; ++y) {
        const double sinT = std::sin(std::numbers::pi * (y + 0.5) / h);
        for (int x = 0; x < w; ++x) {
            const Rgb& c = m_image->at(x, y);
            weights[static_cast<size_t>(y) * w + x] = double{std::max(0.f, c.luminance())} * sinT;
            for (int k = 0; k < 3; ++k) sum[k] += double{c[k]} * sinT;
            solid += sinT;
        }
    }
    m_dist = Distribution2D(weights, w, h);
    // Rows whose centre lies above the horizon are the upper half.
    for (int half = 0; half < 2; ++half) {
        std::vector<double> part(weights.size(), 0.0);
        for (int y = 0; y < h; ++y) {
            if ((2 * y + 1 < h) != (half == 0)) continue;
            for (int x = 0; x < w; ++x) {
                const size_t i = static_cast<size_t>(y) * w + x;
                part[i] = weights[i];
                m_halfSum[half] += weights[i];
            }
        }
        if (m_halfSum[half] > 0) m_half[half] = Distribution2D(part, w, h);
    }
    m_mean = Rgb(static_cast<float>(sum[0] / solid), static_cast<float>(sum[1] / solid),
                 static_cast<float>(sum[2] / solid)) *
             m_scale;
}

Vec3 EnvMapLight::directionOf(Vec2 uv) {
    const float phi = 2.f * kPi * uv.x, theta = kPi * uv.y;
    const float st = std::sin(theta);
    return {st * std::cos(phi), st * std::sin(phi), std::cos(theta)};
}

Vec2 EnvMapLight::uvOf(Vec3 w) {
    float phi = std::atan2(w.y, w.x);
    if (phi < 0.f) phi += 2.f * kPi;
    const float theta = safeAcos(w.z);
    return {phi / (2.f * kPi), theta / kPi};
}

Rgb EnvMapLight::Le(Vec3 w) const {
    const Vec2 uv = uvOf(w);
    const int x =
        std::min(m_image->width - 1, static_cast<int>(uv.x * static_cast<float>(m_image->width)));
    const int y =
        std::min(m_image->height - 1, static_cast<int>(uv.y * static_cast<float>(m_image->height)));
    return m_image->at(x, y) * m_scale;
}

float EnvMapLight::pdfLi(Vec3 w) const {
    const Vec2 uv = uvOf(w);
    const float sinT = std::sin(kPi * uv.y);
    if (sinT <= 0.f) return 0.f;
    return m_dist.pdf(uv) / (2.f * kPi * kPi * sinT);
}

std::optional<LightSample> EnvMapLight::sampleLi(Vec3, Vec2 u) const {
    float pdfUv;
    const Vec2 uv = m_dist.sample(u, &pdfUv);
    const float sinT = std::sin(kPi * uv.y);
    if (pdfUv <= 0.f || sinT <= 0.f) return std::nullopt;
    LightSample s;
    s.wi = directionOf(uv);
    s.pdf = pdfUv / (2.f * kPi * kPi * sinT);
    s.L = Le(s.wi);
    return s;
}

float EnvMapLight::upperShare(Vec3 n) const {
    if (!(m_halfSum[1] > 0)) return 1.f;
    if (!(m_halfSum[0] > 0)) return 0.f;
    const double up = m_halfSum[0] * (1.0 + double{n.z}), down = m_halfSum[1] * (1.0 - double{n.z});
    const double p = up + down > 0 ? up / (up + down) : 0.5;
    return static_cast<float>(std::clamp(p, double{kMinHalf}, 1.0 - double{kMinHalf}));
}

float EnvMapLight::pdfLi(Vec3 w, Vec3 n) const {
    const Vec2 uv = uvOf(w);
    const float sinT = std::sin(kPi * uv.y);
    if (sinT <= 0.f) return 0.f;
    const float pUp = upperShare(n);
    float pdfUv = 0.f;
    if (pUp > 0.f) pdfUv += pUp * m_half[0].pdf(uv);
    if (pUp < 1.f) pdfUv += (1.f - pUp) * m_half[1].pdf(uv);
    return pdfUv / (2.f * kPi * kPi * sinT);
}

std::optional<LightSample> EnvMapLight::sampleLi(Vec3, Vec3 n, Vec2 u) const {
    const float pUp = upperShare(n);
    // The half by u.x, which is then stretched back over [0, 1) for the half's own draw.
    const int half = u.x < pUp ? 0 : 1;
    const float share = half == 0 ? pUp : 1.f - pUp;
    if (!(share > 0.f)) return std::nullopt;
    const Vec2 uh{std::min((half == 0 ? u.x : u.x - pUp) / share, kBelowOne), u.y};
    float pdfUv;
    const Vec2 uv = m_half[half].sample(uh, &pdfUv);
    const float sinT = std::sin(kPi * uv.y);
    if (pdfUv <= 0.f || sinT <= 0.f) return std::nullopt;
    LightSample s;
    s.wi = directionOf(uv);
    s.pdf = share * pdfUv / (2.f * kPi * kPi * sinT);
    s.L = Le(s.wi);
    return s;
}

float EnvMapLight::power(float sceneRadius) const {
    return m_mean.luminance() * kPi * kPi * sceneRadius * sceneRadius;
}

}  // namespace imphoton
