#pragma once
// The sun as an eye sees it: how much of the solar disc is open to a point — directly or
// through windows such as a windshield (the shadow rays of integrators/window_chain.h) — the
// angle of its centre from a line of sight, and the illuminance it makes at the eye on the
// plane normal to that line (the E of the CIE disability-glare equation, CIE 146:2002).
//
// The disc is sampled on a stratified grid of equal solid angles, so the visible fraction of
// a disc cut by an edge is exact to about one stratum (1 / samplesPerSide² of the disc), and
// nothing is random: the same scene gives the same numbers. Window transmittance is that of
// each face in turn; the reflections inside a pane (0.2 % of what it passes) are left out.
#include <string>

#include "imphoton/lights/sun.h"
#include "imphoton/scene/scene.h"

namespace imphoton::sun {

struct SunView {
    double visibleFraction = 0;      ///< of the disc's solid angle, 0..1
    double transmittance = 0;        ///< mean luminance transmittance of the visible part
    double angleFromViewDeg = 0;     ///< between the disc's centre and the line of sight
    double eyeIlluminanceLx = 0;     ///< direct, on the plane normal to the line of sight
    double normalIlluminanceLx = 0;  ///< of the open beam (luminance), on its normal plane
    double luminanceCdM2 = 0;        ///< the disc's luminance as seen (through the windows)
    double solidAngleSr = 0;         ///< of the visible part
    Vec3 direction;                  ///< mean direction of the visible part (else the centre)
    std::string blocker;             ///< the object hiding most of the hidden part, if any
};

/// The scene's sun (the first SunLight among its lights), or nullptr.
const SunLight* findSun(const Scene& scene);

/// The disc of `sun` seen from `eye` (render coordinates) looking along `view` (unit).
/// samplesPerSide² shadow rays (>= 1).
SunView viewSun(const Scene& scene, const SunLight& sun, Vec3 eye, Vec3 view,
                int samplesPerSide = 32);

}  // namespace imphoton::sun
