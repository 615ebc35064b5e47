#pragma once
// A spatial hash grid over points in compressed-row form (SmallVCM's layout): points are
// counting-sorted by hash bucket into one index array; no pointers, O(N) build.
// Different cells can share a bucket, so a query only accepts a candidate whose own cell is
// the cell being visited: every point is seen at most once per query.
//
// Two builds: build() keeps the caller's order and an index array (4 bytes per point);
// buildSorted() puts the points themselves in bucket order, so that a cell's points are
// contiguous and no index array is needed — the caller applies the returned permutation to
// whatever it keeps beside the points.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "imphoton/core/vec.h"

namespace imphoton {

class HashGrid {
  public:
    /// points must outlive the grid (only their positions are read, at build and query).
    void build(const std::vector<Vec3>& points, float cellSize);
    /// Sorts `points` in place into bucket order and builds over them (they must outlive the
    /// grid, unmoved). Returns the permutation: new position k holds old point order[k].
    /// Queries then report positions in the sorted array.
    std::vector<uint32_t> buildSorted(std::span<Vec3> points, float cellSize);

    /// Calls f(index) for every point in the cells overlapping the box [q - r, q + r].
    template <class F>
    void forEachInBox(Vec3 q, float r, F&& f) const {
        if (m_count == 0) return;
        // Only the cells of the box that lie within the points' bounds (the origin is their
        // low corner): a query far from every point — a camera vertex on the road, a caustic
        // map on the dashboard — visits no cell at all.
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(cellCoord(q[a] - r, a), 0);
            hi[a] = std::min(cellCoord(q[a] + r, a), m_hiCell[a]);
            if (lo[a] > hi[a]) return;
        }
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x) visitCell(x, y, z, f);
    }

    /// Calls f(index) for the points in the 2x2x2 cells nearest q: enough to find every
    /// point within half a cell of q (cell size >= 2 r).
    template <class F>
    void forEachNear(Vec3 q, F&& f) const {
        if (m_count == 0) return;
        int c[3], n[3];
        for (int a = 0; a < 3; ++a) {
            const float t = (q[a] - m_origin[a]) * m_inv;
            c[a] = static_cast<int>(std::floor(t));
            n[a] = (t - static_cast<float>(c[a])) < 0.5f ? c[a] - 1 : c[a] + 1;
        }
        for (int k = 0; k < 8; ++k)
            visitCell((k & 1) ? n[0] : c[0], (k & 2) ? n[1] : c[1], (k & 4) ? n[2] : c[2], f);
    }

    size_t bytes() const { return (m_cellStart.size() + m_indices.size()) * sizeof(uint32_t); }
    float cellSize() const { return m_cell; }

  private:
    int cellCoord(float v, int axis) const {
        // Clamped before the conversion: a query a kilometre off a map of millimetre cells
        // lies beyond int (and the clamp keeps it outside the points' cells).
        return static_cast<int>(std::clamp(std::floor((v - m_origin[axis]) * m_inv), -1e9f, 1e9f));
    }
    uint32_t bucket(int x, int y, int z) const {
        const uint32_t h = (static_cast<uint32_t>(x) * 73856093u) ^
                           (static_cast<uint32_t>(y) * 19349663u) ^
                           (static_cast<uint32_t>(z) * 83492791u);
        return h & m_mask;
    }
    template <class F>
    void visitCell(int x, int y, int z, F& f) const {
        const uint32_t b = bucket(x, y, z);
        for (uint32_t i = m_cellStart[b]; i < m_cellStart[b + 1]; ++i) {
            const uint32_t idx = m_indices.empty() ? i : m_indices[i];
            const Vec3 p = m_points[idx];
            if (cellCoord(p.x, 0) != x || cellCoord(p.y, 1) != y || cellCoord(p.z, 2) != z)
                continue;
            f(idx);
        }
    }

    // Counting sort of the points by bucket: fills m_cellStart, returns each point's slot.
    std::vector<uint32_t> sortByBucket(std::span<const Vec3> points, float cellSize);

    const Vec3* m_points = nullptr;
    size_t m_count = 0;
    Vec3 m_origin;
    int m_hiCell[3] = {0, 0, 0};  ///< cell coordinates of the points' high corner
    float m_cell = 1, m_inv = 1;
    uint32_t m_mask = 0;
    std::vector<uint32_t> m_cellStart, m_indices;
};

}  // namespace imphoton
