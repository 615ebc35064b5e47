#include "imphoton/lights/light_selector.h"

namespace imphoton {

DirectLightSelector::DirectLightSelector(const std::vector<Light>* lights,
                                         const Distribution1D* byPower)
    : m_lights(lights), m_byPower(byPower) {
    for (const Light& l : *lights) {
        const float c = std::visit([](const auto& m) { return m.selectionWeight(); }, l);
        m_constant.push_back(std::max(0.f, c));
    }
}

float DirectLightSelector::weights(Vec3 p, float* w) const {
    float sum = 0.f;
    for (size_t i = 0; i < m_lights->size(); ++i) {
        const float v =
            std::visit([&](const auto& m) { return m.weightAt(p, m_constant[i]); }, (*m_lights)[i]);
        w[i] = v;
        sum += v;
    }
    return sum;
}

size_t DirectLightSelector::sample(Vec3 p, float u, float* pmf) const {
    const size_t n = m_lights->size();
    if (n == 1) {
        *pmf = 1.f;
        return 0;
    }
    if (n > kMaxLocal) {
        const size_t i = m_byPower->sample(u);
        *pmf = m_byPower->pmf(i);
        return i;
    }
    float w[kMaxLocal];
    const float sum = weights(p, w);
    if (!(sum > 0.f)) {
        *pmf = 0.f;
        return 0;
    }
    float acc = 0.f;
    const float target = u * sum;
    size_t last = 0;
    for (size_t i = 0; i < n; ++i) {
        if (w[i] <= 0.f) continue;
        last = i;
        acc += w[i];
        if (target < acc) {
            *pmf = w[i] / sum;
            return i;
        }
    }
    *pmf = w[last] / sum;  // rounding at the top end
    return last;
}

float DirectLightSelector::pmf(Vec3 p, size_t i) const {
    const size_t n = m_lights->size();
    if (n == 1) return 1.f;
    if (n > kMaxLocal) return m_byPower->pmf(i);
    float w[kMaxLocal];
    const float sum = weights(p, w);
    return sum > 0.f ? w[i] / sum : 0.f;
}

}  // namespace imphoton
