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

namespace {

// Reorders v[begin, begin + order.size()) so that position k holds old element order[k].
template <class T>
void permute(std::vector<T>& v, size_t begin, const std::vector<uint32_t>& order) {
    const std::vector<T> old(v.begin() + static_cast<std::ptrdiff_t>(begin),
                             v.begin() + static_cast<std::ptrdiff_t>(begin + order.size()));
    for (size_t k = 0; k < order.size(); ++k) v[begin + k] = old[order[k]];
}

}  // namespace

void ImphotonMap::build() {
    m_levels.clear();
    if (m_radii.empty()) return;
    const float rMin = *std::min_element(m_radii.begin(), m_radii.end());
    const float rMax = *std::max_element(m_radii.begin(), m_radii.end());
    const int nLevels = std::max(1, 1 + static_cast<int>(std::floor(std::log2(rMax / rMin))));
    // Counting sort by octave of radius.
    std::vector<uint32_t> level(m_radii.size()), start(static_cast<size_t>(nLevels) + 1, 0);
    for (size_t i = 0; i < m_radii.size(); ++i) {
        const int l = static_cast<int>(std::floor(std::log2(m_radii[i] / rMin)));
        level[i] = static_cast<uint32_t>(std::clamp(l, 0, nLevels - 1));
        ++start[level[i] + 1];
    }
    for (int l = 0; l < nLevels; ++l) start[l + 1] += start[l];
    std::vector<uint32_t> order(m_radii.size()), fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < m_radii.size(); ++i) order[fill[level[i]]++] = static_cast<uint32_t>(i);
    permute(m_centers, 0, order);
    permute(m_radii, 0, order);
    permute(m_records, 0, order);
    // Then each level by grid bucket. The grids point into m_centers, which must not move.
    for (int l = 0; l < nLevels; ++l) {
        const uint32_t b = start[l], e = start[l + 1];
        if (b == e) continue;
        const float levelMax = *std::max_element(m_radii.begin() + b, m_radii.begin() + e);
        Level& lv = m_levels.emplace_back();
        lv.begin = b;
        const std::vector<uint32_t> inLevel =
            lv.grid.buildSorted(std::span<Vec3>(m_centers.data() + b, e - b), 2.f * levelMax);
        permute(m_radii, b, inLevel);
        permute(m_records, b, inLevel);
    }
}

size_t ImphotonMap::bytes() const {
    size_t b = m_centers.size() * sizeof(Vec3) + m_radii.size() * sizeof(float) +
               m_records.size() * sizeof(Imphoton);
    for (const Level& l : m_levels) b += l.grid.bytes();
    return b;
}

}  // namespace imphoton
