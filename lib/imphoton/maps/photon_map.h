#pragma once
// Photon map: light-path hits on non-delta surfaces, with the flux each carries, in a hash
// grid. The caustic map of Cpim (paths L S+ D) and the single map of the PM baseline
// (L (S|D)+ D) are both this structure; they differ in what is stored.
//
// Record: 32 bytes — position 12, flux RGB 12 (float: photons of a 1e9 cd/m² sun and of a
// dark sky share a map, halves would overflow), incoming direction 4 and geometric normal 4
// (octahedral, 16 bits per coordinate); the grid adds 4 bytes of index and the buckets per
// photon, per level with buildLevels().
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/maps/hash_grid.h"
#include "imphoton/maps/oct.h"

namespace imphoton {

struct Photon {
    Rgb flux;        ///< lm per emitted light path of the phase (divide by N_L)
    uint32_t wiOct;  ///< direction toward where the light came from
    uint32_t nOct;   ///< geometric normal of the surface hit, on the side the light arrived
};
static_assert(sizeof(Photon) + sizeof(Vec3) == 32, "photon record is 32 bytes");

class PhotonMap {
  public:
    void clear() {
        m_positions.clear();
        m_photons.clear();
    }
    void add(Vec3 p, const Photon& ph) {
        m_positions.push_back(p);
        m_photons.push_back(ph);
    }
    void append(const PhotonMap& o) {
        m_positions.insert(m_positions.end(), o.m_positions.begin(), o.m_positions.end());
        m_photons.insert(m_photons.end(), o.m_photons.begin(), o.m_photons.end());
    }
    /// Builds the grid for queries of radius up to about `typicalRadius`.
    void build(float typicalRadius) {
        m_levels.clear();
        m_grid.build(m_positions, 2.f * typicalRadius);
    }
    /// Builds one grid per octave of query radius, from rMin up (at most 16): for maps whose
    /// queries range over decades of radius (the gather radius follows the camera path's
    /// length; on the HUD scene from the dashboard at 1 m to the road at 100 m), where one
    /// cell size makes either the near queries test every photon or the far ones visit
    /// thousands of cells. A query uses the grid whose cells are at least its diameter.
    void buildLevels(float rMin, float rMax) {
        m_levels.clear();
        m_grid = HashGrid{};
        const int n = std::clamp(1 + static_cast<int>(std::ceil(std::log2(rMax / rMin))), 1, 16);
        m_levels.resize(static_cast<size_t>(n));
        m_rMin = rMin;
        for (int k = 0; k < n; ++k)
            m_levels[static_cast<size_t>(k)].build(m_positions, 2.f * rMin * std::ldexp(1.f, k));
    }

    size_t size() const { return m_photons.size(); }
    const std::vector<Vec3>& positions() const { return m_positions; }
    size_t bytes() const {
        size_t b =
            m_positions.size() * sizeof(Vec3) + m_photons.size() * sizeof(Photon) + m_grid.bytes();
        for (const HashGrid& g : m_levels) b += g.bytes();
        return b;
    }

    /// Calls f(index, photon) — or f(index, photon, squared distance) — for every photon
    /// within r of q; returns the number of candidates tested (a cost measure).
    template <class F>
    uint32_t forEachWithin(Vec3 q, float r, F&& f) const {
        const float r2 = r * r;
        uint32_t candidates = 0;
        const HashGrid& grid = m_levels.empty() ? m_grid : m_levels[levelFor(r)];
        grid.forEachInBox(q, r, [&](uint32_t i) {
            ++candidates;
            const float d2 = lengthSquared(m_positions[i] - q);
            if (!(d2 < r2)) return;
            if constexpr (std::is_invocable_v<F&, uint32_t, const Photon&, float>)
                f(i, m_photons[i], d2);
            else
                f(i, m_photons[i]);
        });
        return candidates;
    }

  private:
    size_t levelFor(float r) const {
        const int k = static_cast<int>(std::ceil(std::log2(std::max(r / m_rMin, 1.f))));
        return static_cast<size_t>(std::clamp(k, 0, static_cast<int>(m_levels.size()) - 1));
    }

    std::vector<Vec3> m_positions;
    std::vector<Photon> m_photons;
    HashGrid m_grid;
    std::vector<HashGrid> m_levels;  // buildLevels(): cells 2 rMin 2^k
    float m_rMin = 1;
};

}  // namespace imphoton
