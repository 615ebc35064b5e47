#pragma once
// The closed set of light models, and power-proportional light selection.
#include <variant>
#include <vector>

#include "imphoton/core/distribution.h"
#include "imphoton/lights/area.h"
#include "imphoton/lights/envmap.h"
#include "imphoton/lights/point.h"
#include "imphoton/lights/sun.h"

namespace imphoton {

using Light =
    std::variant<PointLight, SpotLight, AreaLight, SunLight, UniformSkyLight, EnvMapLight>;

/// Lights at infinity: they are seen by rays that leave the scene.
inline bool isInfinite(const Light& l) {
    return std::holds_alternative<SunLight>(l) || std::holds_alternative<UniformSkyLight>(l) ||
           std::holds_alternative<EnvMapLight>(l);
}

inline float lightPower(const Light& l, float sceneRadius) {
    return std::visit(
        [&](const auto& m) -> float {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, SunLight> || std::is_same_v<T, UniformSkyLight> ||
                          std::is_same_v<T, EnvMapLight>)
                return m.power(sceneRadius);
            else
                return m.power();
        },
        l);
}

/// Radiance arriving along a ray that left the scene in direction w (unit).
inline Rgb infiniteLe(const Light& l, Vec3 w) {
    if (auto* s = std::get_if<SunLight>(&l)) return s->Le(w);
    if (auto* s = std::get_if<UniformSkyLight>(&l)) return s->Le(w);
    if (auto* s = std::get_if<EnvMapLight>(&l)) return s->Le(w);
    return {};
}
inline float infinitePdfLi(const Light& l, Vec3 w) {
    if (auto* s = std::get_if<SunLight>(&l)) return s->pdfLi(w);
    if (auto* s = std::get_if<UniformSkyLight>(&l)) return s->pdfLi(w);
    if (auto* s = std::get_if<EnvMapLight>(&l)) return s->pdfLi(w);
    return 0.f;
}

inline std::optional<LightSample> sampleLight(const Light& l, Vec3 p, Vec2 u) {
    return std::visit([&](const auto& m) { return m.sampleLi(p, u); }, l);
}

}  // namespace imphoton
