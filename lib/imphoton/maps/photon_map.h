#pragma once
// Photon map: light-path hits on non-delta surfaces, with the flux each carries, in a hash
// grid. The caustic map of Cpim (paths L S+ D) and the single map of the PM baseline
// (L (S|D)+ D) are both this structure; they differ in what is stored.
//
// Record: 32 bytes — position 12, flux RGB 12 (float: photons of a 1e9 cd/m² sun and of a
// dark sky share a map, halves would overflow), incoming direction 4 and geometric normal 4
// (octahedral, 16 bits per coordinate).
#include <cstdint>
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
    void build(float typicalRadius) { m_grid.build(m_positions, 2.f * typicalRadius); }

    size_t size() const { return m_photons.size(); }
    size_t bytes() const {
        return m_positions.size() * sizeof(Vec3) + m_photons.size() * sizeof(Photon) +
               m_grid.bytes();
    }

    /// Calls f(index, photon) for every photon within r of q; returns the number of
    /// candidates tested (a cost measure).
    template <class F>
    uint32_t forEachWithin(Vec3 q, float r, F&& f) const {
        const float r2 = r * r;
        uint32_t candidates = 0;
        m_grid.forEachInBox(q, r, [&](uint32_t i) {
            ++candidates;
            if (lengthSquared(m_positions[i] - q) < r2) f(i, m_photons[i]);
        });
        return candidates;
    }

  private:
    std::vector<Vec3> m_positions;
    std::vector<Photon> m_photons;
    HashGrid m_grid;
};

}  // namespace imphoton
