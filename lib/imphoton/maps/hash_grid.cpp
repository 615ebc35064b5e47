#include "imphoton/maps/hash_grid.h"

#include <algorithm>
#include <bit>

namespace imphoton {

std::vector<uint32_t> HashGrid::sortByBucket(std::span<const Vec3> points, float cellSize) {
    m_points = points.data();
    m_count = points.size();
    m_cell = cellSize;
    m_inv = 1.f / cellSize;
    m_indices.clear();
    m_cellStart.clear();
    if (points.empty()) return {};
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    m_origin = lo;
    for (int a = 0; a < 3; ++a) m_hiCell[a] = cellCoord(hi[a], a);
    const auto buckets = std::bit_ceil(static_cast<uint32_t>(points.size()));
    m_mask = buckets - 1;
    // Counting sort by bucket: count, prefix sum, scatter.
    std::vector<uint32_t> keys(points.size());
    m_cellStart.assign(buckets + 1, 0);
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec3 p = points[i];
        keys[i] = bucket(cellCoord(p.x, 0), cellCoord(p.y, 1), cellCoord(p.z, 2));
        ++m_cellStart[keys[i] + 1];
    }
    for (uint32_t b = 0; b < buckets; ++b) m_cellStart[b + 1] += m_cellStart[b];
    std::vector<uint32_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
    for (uint32_t& k : keys) k = fill[k]++;
    return keys;
}

void HashGrid::build(const std::vector<Vec3>& points, float cellSize) {
    const std::vector<uint32_t> slot = sortByBucket(points, cellSize);
    m_indices.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) m_indices[slot[i]] = static_cast<uint32_t>(i);
}

std::vector<uint32_t> HashGrid::buildSorted(std::span<Vec3> points, float cellSize) {
    const std::vector<uint32_t> slot = sortByBucket(points, cellSize);
    std::vector<uint32_t> order(points.size());
    for (size_t i = 0; i < points.size(); ++i) order[slot[i]] = static_cast<uint32_t>(i);
    const std::vector<Vec3> old(points.begin(), points.end());
    for (size_t k = 0; k < points.size(); ++k) points[k] = old[order[k]];
    return order;
}

}  // namespace imphoton
