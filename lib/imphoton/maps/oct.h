#pragma once
// Unit vectors in 32 bits: octahedral mapping (Cigolle et al. 2014, JCGT 3(2)), 16 bits per
// coordinate; the error is below 1e-4 rad, far below what the surface tests need.
#include <cstdint>

#include "imphoton/core/vec.h"

namespace imphoton {

inline uint32_t encodeOct(Vec3 v) {
    const float l1 = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
    float x = v.x / l1, y = v.y / l1;
    if (v.z < 0.f) {
        const float ox = (1.f - std::fabs(y)) * (x >= 0.f ? 1.f : -1.f);
        const float oy = (1.f - std::fabs(x)) * (y >= 0.f ? 1.f : -1.f);
        x = ox, y = oy;
    }
    auto q = [](float f) {
        return static_cast<uint32_t>(std::lround((clamp(f, -1.f, 1.f) * 0.5f + 0.5f) * 65535.f));
    };
    return q(x) | (q(y) << 16);
}

inline Vec3 decodeOct(uint32_t e) {
    float x = static_cast<float>(e & 0xffffu) / 65535.f * 2.f - 1.f;
    float y = static_cast<float>(e >> 16) / 65535.f * 2.f - 1.f;
    const float z = 1.f - std::fabs(x) - std::fabs(y);
    if (z < 0.f) {
        const float ox = (1.f - std::fabs(y)) * (x >= 0.f ? 1.f : -1.f);
        const float oy = (1.f - std::fabs(x)) * (y >= 0.f ? 1.f : -1.f);
        x = ox, y = oy;
    }
    return normalize(Vec3(x, y, z));
}

}  // namespace imphoton
