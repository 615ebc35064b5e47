#pragma once
// The baseline: classic bidirectional ray tracing with one photon map for caustic and
// indirect light (Jensen 1996; the paper's Figure 1), progressive over phases.
//
// Path-space coverage (Heckbert notation, light on the left):
//   E S* L              camera path through specular vertices hitting an emitter (weight 1)
//   L D_x1 S* E         direct light at the first non-delta camera vertex x1: next-event
//                       estimation and BSDF sampling combined by MIS
//   L (S|D)+ D_x1 S* E  the photon map at x1: photons are stored at every non-delta
//                       light-path hit except the first (that one is direct light)
// The three sets are disjoint and cover every path; the camera path ends at x1.
#include "imphoton/integrators/method.h"
#include "imphoton/maps/photon_map.h"

namespace imphoton {

class PhotonMapper final : public Integrator {
  public:
    PhaseStats runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) override;

  private:
    PhotonMap m_map;  // kept between phases only to reuse its memory
};

/// The photon mapper as the method registry lists it.
const Method& photonMapperMethod();

}  // namespace imphoton
