#include "imphoton/maps/imphoton_map.h"

#include <algorithm>
#include <cmath>

namespace imphoton {

void ImphotonMap::clear() {
    m_centers.clear();
    m_radii.clear();
    m_records.clear();
    m_levels.clear();
}

void ImphotonMap::add(Vec3 p, float r, const Imphoton& rec) {
    m_centers.push_back(p);
    m_radii.push_back(r);
    m_records.push_back(rec);
}

void ImphotonMap::build() {
    m_levels.clear();
    if (m_radii.empty()) return;
    const float rMin = *std::min_element(m_radii.begin(), m_radii.end());
    const float rMax = *std::max_element(m_radii.begin(), m_radii.end());
    const int nLevels = 1 + static_cast<int>(std::floor(std::log2(rMax / rMin)));
    m_levels.resize(static_cast<size_t>(std::max(1, nLevels)));
    for (uint32_t i = 0; i < m_radii.size(); ++i) {
        int l = static_cast<int>(std::floor(std::log2(m_radii[i] / rMin)));
        l = std::clamp(l, 0, static_cast<int>(m_levels.size()) - 1);
        m_levels[l].members.push_back(i);
        m_levels[l].centers.push_back(m_centers[i]);
    }
    // Drop empty levels before building: a grid refers to its level's centre array, so the
    // levels must not move afterwards.
    m_levels.erase(std::remove_if(m_levels.begin(), m_levels.end(),
                                  [](const Level& l) { return l.members.empty(); }),
                   m_levels.end());
    for (Level& lv : m_levels) {
        float levelMax = 0;
        for (uint32_t i : lv.members) levelMax = std::max(levelMax, m_radii[i]);
        lv.grid.build(lv.centers, 2.f * levelMax);
    }
}

size_t ImphotonMap::bytes() const {
    size_t b = m_centers.size() * sizeof(Vec3) + m_radii.size() * sizeof(float) +
               m_records.size() * sizeof(Imphoton);
    for (const Level& l : m_levels)
        b += l.members.size() * sizeof(uint32_t) + l.centers.size() * sizeof(Vec3) + l.grid.bytes();
    return b;
}

}  // namespace imphoton
