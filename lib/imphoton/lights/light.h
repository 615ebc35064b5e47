#pragma once
// The closed set of light models, the contract they share, and the calls that dispatch on it.
#include <concepts>
#include <optional>
#include <variant>
#include <vector>

#include "imphoton/core/distribution.h"
#include "imphoton/lights/area.h"
#include "imphoton/lights/envmap.h"
#include "imphoton/lights/luminaire.h"
#include "imphoton/lights/point.h"
#include "imphoton/lights/sun.h"

namespace imphoton {

/// The contract every light model meets (positions in render coordinates, metres; light in
/// photometric units of core/rgb.h):
///   sampleLi(p, u)       next-event estimation from a receiving point p (light_sample.h:
///                        wi toward the light, pdf in solid angle at p, 1 for delta lights)
///   sampleLe(u1, u2, rng, center, radius)   an emitted ray and its flux (EmissionSample);
///                        center and radius bound the scene (lights at infinity emit from
///                        its disc)
///   power(sceneRadius)   its flux in lm (lights at infinity: through the scene's disc)
///   selectionWeight()    the constant part of its next-event selection weight, and
///   weightAt(p, w)       that weight w at receiving point p (light_selector.h)
///   bounds()             a sphere that holds it, none for lights at infinity
///   kAtInfinity          true for lights seen by rays that leave the scene, which also
///                        give Le(w) and pdfLi(w) along such a ray's direction w
template <class L>
concept LightModel = requires(const L l, Vec3 p, Vec2 u, Pcg32& rng, float r) {
    { l.sampleLi(p, u) } -> std::same_as<std::optional<LightSample>>;
    { l.sampleLe(u, u, rng, p, r) } -> std::same_as<std::optional<EmissionSample>>;
    { l.power(r) } -> std::same_as<float>;
    { l.selectionWeight() } -> std::same_as<float>;
    { l.weightAt(p, r) } -> std::same_as<float>;
    { l.bounds() } -> std::same_as<std::optional<LightBound>>;
    { L::kAtInfinity } -> std::convertible_to<bool>;
};

using Light = std::variant<PointLight, SpotLight, AreaLight, SunLight, UniformSkyLight, EnvMapLight,
                           LuminaireLight>;

static_assert(LightModel<PointLight> && LightModel<SpotLight> && LightModel<AreaLight> &&
              LightModel<SunLight> && LightModel<UniformSkyLight> && LightModel<EnvMapLight> &&
              LightModel<LuminaireLight>);

/// Lights at infinity: they are seen by rays that leave the scene.
inline bool isInfinite(const Light& l) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kAtInfinity; }, l);
}

inline float lightPower(const Light& l, float sceneRadius) {
    return std::visit([&](const auto& m) { return m.power(sceneRadius); }, l);
}

/// Radiance arriving along a ray that left the scene in direction w (unit).
inline Rgb infiniteLe(const Light& l, Vec3 w) {
    return std::visit(
        [&](const auto& m) -> Rgb {
            if constexpr (std::decay_t<decltype(m)>::kAtInfinity)
                return m.Le(w);
            else
                return {};
        },
        l);
}
inline std::optional<LightSample> sampleLight(const Light& l, Vec3 p, Vec2 u) {
    return std::visit([&](const auto& m) { return m.sampleLi(p, u); }, l);
}

/// Next-event estimation toward a receiver at p whose normal on its receiving side is n:
/// the models that sample better knowing it (the environment map's halves) use it.
inline std::optional<LightSample> sampleLight(const Light& l, Vec3 p, Vec3 n, Vec2 u) {
    return std::visit(
        [&](const auto& m) {
            if constexpr (requires { m.sampleLi(p, n, u); })
                return m.sampleLi(p, n, u);
            else
                return m.sampleLi(p, u);
        },
        l);
}
/// The pdf of that sampling for a ray that left the scene in direction w.
inline float infinitePdfLi(const Light& l, Vec3 w, Vec3 n) {
    return std::visit(
        [&](const auto& m) -> float {
            if constexpr (!std::decay_t<decltype(m)>::kAtInfinity)
                return 0.f;
            else if constexpr (requires { m.pdfLi(w, n); })
                return m.pdfLi(w, n);
            else
                return m.pdfLi(w);
        },
        l);
}

inline std::optional<LightBound> lightBounds(const Light& l) {
    return std::visit([](const auto& m) { return m.bounds(); }, l);
}

}  // namespace imphoton
