#pragma once
// cpim's step 4: the imphotons the camera rows stored, with their filter groups, into the
// phase's imphoton map (one grid per octave of radius) and the phase's filter-group lists.
#include <vector>

#include "imphoton/integrators/cpim/cpim_camera.h"
#include "imphoton/integrators/cpim/first_vertex_filter.h"
#include "imphoton/maps/imphoton_map.h"

namespace imphoton {

/// The rows' counters go into `st` (rays, camera cost, light events, dropped samples);
/// returns the caustic-map candidates the rows tested. The rows are emptied.
uint64_t buildImphotonMap(std::vector<CpimRow>& rows, ImphotonMap* imphotons, FilterGroups* filter,
                          PhaseStats* st);

}  // namespace imphoton
