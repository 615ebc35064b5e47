#pragma once
// The imphoton map: spheres stored at camera-path vertices, found by the light hits that
// fall inside them (the paper's "visibility map"). Radii vary by decades (they grow with
// the camera path length), so spheres go into one hash grid per octave of radius, each with
// cells of twice the largest radius of its octave; a query visits 2x2x2 cells per non-empty
// level (docs/architecture.md, "Maps"). build() sorts the spheres by level and, within a level, by
// grid bucket: a cell's spheres are contiguous and no index array is kept.
//
// Record: 16 bytes hot (centre, radius) + 36 bytes cold (pixel 4, weight RGB 12, geometric
// normal 4, shading normal 4, outgoing direction 4, material 4, texture coordinates 4 as
// two 16-bit fractions) = 52 bytes, plus the grids' bucket starts (4 to 8 bytes a sphere).
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/maps/hash_grid.h"
#include "imphoton/maps/oct.h"

namespace imphoton {

struct Imphoton {
    uint32_t pixel;
    Rgb weight;  ///< camera throughput to the vertex, over pi r² (BSDF at the vertex not included)
    uint32_t ngOct, nsOct, woOct;
    uint32_t material;
    uint32_t uv16;  ///< texture coordinates, 16 bits each, fractional part
};
static_assert(sizeof(Imphoton) == 36, "imphoton cold record is 36 bytes");

/// Imphoton::uv16: the fractional parts of the texture coordinates in 16 bits each.
inline uint32_t packUv(Vec2 uv) {
    auto q = [](float f) {
        return static_cast<uint32_t>(std::lround((f - std::floor(f)) * 65535.f));
    };
    return q(uv.x) | (q(uv.y) << 16);
}
inline Vec2 unpackUv(uint32_t p) {
    return {static_cast<float>(p & 0xffffu) / 65535.f, static_cast<float>(p >> 16) / 65535.f};
}

class ImphotonMap {
  public:
    void clear();
    void add(Vec3 p, float r, const Imphoton& rec);
    /// Groups spheres into octave levels and builds each level's grid. Reorders the spheres:
    /// indices given to add() do not survive it.
    void build();

    size_t size() const { return m_records.size(); }
    size_t bytes() const;
    const Imphoton& record(uint32_t i) const { return m_records[i]; }
    float radius(uint32_t i) const { return m_radii[i]; }
    Vec3 center(uint32_t i) const { return m_centers[i]; }

    /// Calls f(index) — or f(index, squared distance to the centre) — for every sphere that
    /// contains q; returns the number of candidates tested (a cost measure).
    template <class F>
    uint32_t forEachContaining(Vec3 q, F&& f) const {
        uint32_t candidates = 0;
        for (const Level& l : m_levels) {
            l.grid.forEachNear(q, [&](uint32_t j) {
                ++candidates;
                const uint32_t i = l.begin + j;
                const float r = m_radii[i];
                const float d2 = lengthSquared(m_centers[i] - q);
                if (!(d2 < r * r)) return;
                if constexpr (std::is_invocable_v<F&, uint32_t, float>)
                    f(i, d2);
                else
                    f(i);
            });
        }
        return candidates;
    }

  private:
    struct Level {
        uint32_t begin;  // the level's spheres are [begin, begin + its grid's size)
        HashGrid grid;
    };
    std::vector<Vec3> m_centers;
    std::vector<float> m_radii;
    std::vector<Imphoton> m_records;
    std::vector<Level> m_levels;
};

}  // namespace imphoton
