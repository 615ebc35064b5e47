#pragma once
// cpim's step 5: the kept forward rays continue from y_f; every non-delta hit after it that
// falls inside an imphoton sphere (and faces the way the imphoton's surface does) adds the
// light path's flux times the imphoton's BSDF to that imphoton, per light-path half — and
// then the imphotons' light goes to their pixels or filter groups.
#include <array>
#include <cstdint>
#include <vector>

#include "imphoton/integrators/cpim/first_vertex_filter.h"
#include "imphoton/integrators/cpim/forward_pass.h"
#include "imphoton/maps/imphoton_map.h"

namespace imphoton {

struct Continuation {
    /// Per imphoton: the flux RGB gathered from light-path half 0, then from half 1, then
    /// (both halves) what the hits within half its radius give a sphere of that radius — 4x
    /// their flux — for the density estimate's bias (halfRadiusBias).
    static constexpr size_t kInner = 6;
    std::vector<std::array<double, 9>> phi;
    uint64_t rays = 0;               ///< every continuation ray
    uint64_t hits = 0;               ///< every imphoton hit (a probe phase counts them only)
    uint64_t pathsThatHit = 0;       ///< forward states with at least one imphoton hit, likewise
    uint64_t aimedPathsThatHit = 0;  ///< those of them from the guide's stream (light_guide.h)
    double usedRays = 0;             ///< the rays whose hits were used (none in a probe phase)
    uint64_t candidates = 0;         ///< imphotons tested, likewise
    uint64_t usedHits = 0;           ///< likewise
};

/// Splats are recorded per block of paths and summed in block order, so the result is the
/// same for any number of threads; blocks are processed in waves so that the splat lists
/// stay a few megabytes whatever the phase size. States below `stateSplit` are light-path
/// half 0. With `probe` the hits are counted, not used (cpim.h, starved imphotons).
Continuation continueForwardRays(const Scene& scene, int maxDepth,
                                 const std::vector<const ForwardState*>& states, size_t stateSplit,
                                 const ImphotonMap& imphotons, bool probe);

/// The imphotons' light, per camera sample (1 / spp of an imphoton's weight goes to its pixel)
/// and per light path (1 / nL): to the pixel and the quarter split, or to the filter group.
/// Their bias goes to out->bias (when it is sized) at the imphoton's pixel: a filter group's
/// weighted by the group's mean modulation, the filter spreading its light but not changing
/// what it adds up to nearby.
void splatImphotons(const Continuation& c, double invNL, float invSpp, const ImphotonMap& imphotons,
                    FilterGroups* filter, PhaseImage* out, QuarterSplit* quarters);

}  // namespace imphoton
