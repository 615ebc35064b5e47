#pragma once
// Polarization along a camera path's specular chain. A camera path is traced from the eye;
// light runs it backwards. What the camera records of light arriving along the path's current
// segment is row · S, where S is that light's Stokes vector in the segment's reference frame
// (polarization/stokes.h) and `row` the first row of (analyzer · M_1 · ... · M_k), M_i the
// Mueller matrices of the delta events passed so far, each relative to the unpolarized factor
// the path's scalar throughput already carries (M / M00: beta stays what it is in a scalar
// scene, and beta · row · S is the polarized estimate; the dielectric's choice of reflection
// or transmission with its unpolarized probability stays unbiased). Each event is taken in
// its s/p basis (s = the camera ray × the normal, perpendicular to the plane of incidence),
// and the row is turned from the segment's frame to it; the light arriving at the event then
// has s as its frame. The first diffuse or glossy event depolarizes: its BRDF is for
// unpolarized light, so the row collapses to its first element, folded into beta, and the rest
// of the path is scalar. Emitters give S = (1, d, 0, 0) in the basis of their axis projected
// perpendicular to the ray (d the degree); lights at infinity are unpolarized.
#include <array>

#include "imphoton/scene/scene.h"

namespace imphoton {

struct PolarizedChain {
    bool active = false;
    std::array<double, 4> row{1, 0, 0, 0};
    Vec3d x;  ///< reference direction of the current segment's light, perpendicular to it

    /// At the camera ray `d` (from the eye): active in a polarized scene, with the analyzer.
    void start(const Scene& scene, Vec3 d) {
        active = scene.transport().polarized;
        if (active) startChain(scene, d);
    }
    /// A delta event at a surface with unit outward normal n (SurfaceHit::ng): the camera ray
    /// arrived along dIn and leaves along dOut. Only while active.
    void deltaEvent(const Material& m, Vec3 n, Vec3 dIn, Vec3 dOut, bool transmission);
    /// The factor for an emitter's light arriving along the current segment (camera ray dIn).
    /// Only while active.
    double emitted(const Material& m, Vec3 dIn) const;
    /// Unpolarized light arriving (a light at infinity) or the first non-delta event: the
    /// factor, and the chain ends. Only while active.
    double depolarize() {
        active = false;
        return row[0];
    }

  private:
    void startChain(const Scene& scene, Vec3 d);
};

}  // namespace imphoton
