#pragma once
// Polarization along a path's specular chain, from the camera (PolarizedChain) and from a
// light (PolarizedLight). Each delta event is taken in its s/p basis: s = the ray × the
// normal, perpendicular to the plane of incidence (polarization/stokes.h for the frames); the
// state is turned into it from the frame it arrived in, and leaves with s as its frame.
// Mueller matrices are used relative to the unpolarized factor the path's scalar throughput
// already carries (M / M00): beta stays what it is in a scalar scene, and beta times the
// polarized factor is the estimate; the dielectric's choice of reflection or transmission
// with its unpolarized probability stays unbiased. The first diffuse or glossy event
// depolarizes (their BRDFs are for unpolarized light): the factor is folded into beta and the
// path goes on unpolarized; a later delta chain (glass between a wall and a polarized lamp, a
// polarizer sheet) is followed again from there.
//
// Camera side: a camera path is traced from the eye and light runs it backwards. What the
// camera records of light arriving along the current segment is row · S, S the light's Stokes
// vector in the segment's frame and `row` the first row of (analyzer · M_1 · ... · M_k).
// Emitters give S = (1, d, 0, 0) in the basis of their axis projected perpendicular to the
// ray (d the degree); lights at infinity are unpolarized.
//
// Light side: a light path carries S itself, relative, from its emitter along its delta
// chains; at each non-delta hit the photon (or the forward ray) gets S0 as its factor.
// Whether an event is a transmission follows from its two directions (both running against
// the normal, or both with it), so the events take the directions only.
#include <array>

#include "imphoton/polarization/mueller.h"
#include "imphoton/scene/scene.h"

namespace imphoton {

struct PolarizedChain {
    bool active = false;
    std::array<double, 4> row{1, 0, 0, 0};
    /// Reference direction of the current segment's light, perpendicular to it; zero while
    /// the state is unpolarized (no frame needed).
    Vec3d x;

    /// At the camera ray `d` (from the eye): active in a polarized scene, with the analyzer.
    void start(const Scene& scene, Vec3 d) {
        active = scene.transport().polarized;
        if (active) startChain(scene, d, true);
    }
    /// A shadow ray along d from a point that depolarizes (next-event estimation through
    /// windows): active in a polarized scene, no analyzer.
    void startAtSurface(const Scene& scene, Vec3 d) {
        active = scene.transport().polarized;
        if (active) startChain(scene, d, false);
    }
    /// A delta event at a surface with unit normal n (either side): the camera ray arrived
    /// along dIn and leaves along dOut. Only while active.
    void deltaEvent(const Material& m, Vec3 n, Vec3 dIn, Vec3 dOut);
    /// The factor for an emitter's light arriving along the current segment (camera ray dIn).
    /// Only while active.
    double emitted(const Material& m, Vec3 dIn) const;
    /// Unpolarized light arriving (a light at infinity) or a non-delta event: the factor; the
    /// chain starts again, unpolarized. Only while active.
    double depolarize() {
        const double f = row[0];
        row = {1, 0, 0, 0};
        x = {};
        return f;
    }

  private:
    void startChain(const Scene& scene, Vec3 d, bool analyzer);
};

struct PolarizedLight {
    bool active = false;
    polarization::Stokes s{{1, 0, 0, 0}};
    Vec3d x;  ///< reference direction of s, perpendicular to the current segment; zero: none

    /// Light leaving its light along d: active in a polarized scene; polarized when the
    /// emitter is (nullptr: unpolarized).
    void start(const Scene& scene, const Material* emitter, Vec3 d);
    /// A delta event at a surface with unit normal n (either side): the light arrived along
    /// dIn and leaves along dOut. Only while active.
    void deltaEvent(const Material& m, Vec3 n, Vec3 dIn, Vec3 dOut);
    /// At a non-delta hit: the light's factor; it leaves unpolarized.
    double depolarize() {
        const double f = s[0];
        s = polarization::Stokes::unpolarized(1);
        x = {};
        return f;
    }
};

}  // namespace imphoton
