#pragma once
// Light from infinity through windows: the path-space rule every method shares.
//
// A pane of glass (two parallel faces) or a thin coating hands a ray on in the direction it
// came: the refractions in and out cancel. So a light at infinity (sun, sky) reaches a point
// x through a window along w with its radiance along w times the faces' transmittances, and
// next-event estimation can sample that as it samples an open sky: the shadow ray goes on
// through the window, transmitting for certain at each face, and counts if it leaves the
// scene along w. Without this, sunlight through a windshield onto a dashboard is a caustic
// (L S S D) that a path tracer finds only by hitting the 0.5° solar disc by chance — on the
// HUD scene, fireflies that carried 9 % of the image's luminance — and that photon methods
// must trace from a light covering a kilometre-wide scene.
//
// The partition (Heckbert notation; T a delta transmission, L_inf a light at infinity):
//  - a *window chain* is T+ between a non-delta vertex x and L_inf whose direction out of
//    x and direction into the light differ by less than kWindowAngle. (1e-5 rad: a pane
//    built in floats bends by ~1e-7, a HUD wedge windshield by 2.5e-4, which is outside.)
//  - L_inf (window chain) x: next-event estimation at x, MIS-weighted against BSDF sampling
//    at x exactly as for an unobstructed light (the BSDF pdf of the direction at x against
//    the light's pdf); a BSDF-sampled path that leaves the scene after a window chain takes
//    the complementary weight instead of weight 1.
//  - so photon maps keep no photon of a light at infinity at its first non-delta hit after
//    a window chain: that light belongs to next-event estimation.
// Chains with a reflection inside (T R R T in a pane, 0.2 % of what it passes) or that bend
// the ray (lenses, prisms, wedges) stay caustics, as before.
#include "imphoton/materials/bsdf.h"
#include "imphoton/scene/scene.h"

namespace imphoton {

inline constexpr float kWindowAngle = 1e-5f;
/// Faces a shadow ray crosses at most (a windshield is 2, a double-glazed window 4).
inline constexpr int kMaxWindowFaces = 8;

/// Directions equal to within kWindowAngle (|a - b| is the angle for small angles).
inline bool sameDirection(Vec3 a, Vec3 b) {
    return lengthSquared(a - b) < kWindowAngle * kWindowAngle;
}

/// Follows a path's events since it left its last non-delta vertex (a camera path) or its
/// light at infinity (a light path): whether they form a window chain so far.
struct WindowChain {
    Vec3 w;             ///< the direction it left in
    bool open = false;  ///< only delta transmissions since then, at most kMaxWindowFaces
    int faces = 0;
    void start(Vec3 d) {
        w = d;
        open = true;
        faces = 0;
    }
    void stop() { open = false; }
    void deltaEvent(bool transmission) {
        open = open && transmission && ++faces <= kMaxWindowFaces;
    }
    /// Whether a ray along d now has come by a window chain: a camera ray leaving the scene
    /// (the BSDF half of next-event estimation), a light ray at its first non-delta hit
    /// (no photon: next-event estimation has it).
    bool unbentTo(Vec3 d) const { return open && sameDirection(w, d); }
};

/// The transmittance (radiance mode, f|cos| per face) of the window chain that a shadow ray
/// toward a light at infinity, blocked by a window, finds: zero when something opaque blocks
/// it, a face reflects totally, the chain bends the ray or it crosses more than
/// kMaxWindowFaces faces. *exit (if given) receives the direction it leaves the scene in;
/// *stoppedAt (if given) the opaque surface that stopped it (geomId says which object).
/// Adds the rays it traces to *rays.
Rgb windowTransmittance(const Scene& scene, Ray shadowRay, uint64_t* rays, Vec3* exit = nullptr,
                        SurfaceHit* stoppedAt = nullptr);

}  // namespace imphoton
