#pragma once
// The HUD's polarization: the LCD's linearly polarized light (its axis turned so that at the
// windshield the E field lies at the chosen angle from s), the windshield's reflection as a
// Mueller matrix in the s/p basis of its inner surface (the inner surface's reflection, the
// ghost by the outer one, a p-reflecting film midway in the glass), and polarized sunglasses
// before the eye. These give the factor the rendered symbol is checked against and what
// `imphoton hud` reports for the chosen state.
#include <cmath>

#include "imphoton/hud/hud_optics.h"
#include "imphoton/polarization/mueller.h"

namespace imphoton::hud {

/// Whether the HUD's light needs polarized transport: a polarized LCD, a p film or sunglasses.
inline bool hudIsPolarized(const HudParams& p) {
    return p.pguPolarized || p.pFilmReflectance > 0 || p.sunglasses;
}

/// The images the windshield makes of the LCD, each a Mueller matrix (s/p basis of the inner
/// surface, incidence cosine cosI): the inner surface's reflection, the film's (zero without
/// one) and the ghosts — the outer surface's and those of the light reflected back and forth
/// between the surfaces (for s light they add 2 % to the first two images; the film's own
/// back-and-forth reflections are left out). The coated model: its reflectance, no film and
/// no ghost.
struct WindshieldImages {
    polarization::Mueller inner, film, ghost, furtherGhosts;
};
WindshieldImages windshieldImages(const HudParams& p, double cosI);

/// The chain's luminance factor (concave R x fold R x the windshield) in the HUD's polarization
/// state, split into the primary image (inner surface and film) and the ghost, for an eye
/// without sunglasses (analyzerAngle NaN) or with them, their axis at analyzerAngle (radians)
/// from s towards p in the reflected ray's basis.
struct StateFactor {
    double primary = 0, ghost = 0, furtherGhosts = 0;
    /// Where the images overlap (a symbol wider than their offsets): all of them.
    double total() const { return primary + ghost + furtherGhosts; }
};
StateFactor stateChainFactor(const HudParams& p, double cosI, double analyzerAngle = NAN);

/// The factor the renderer realises where the windshield's images overlap: the state's (all
/// images) where the HUD's light is polarized, else the scalar code's chainFactor.
double renderedChainFactor(const HudParams& p, double cosI, double analyzerAngle = NAN);

/// The factor the renderer realises for an unpolarized LCD, without sunglasses (the scalar
/// code's unless a p film polarizes the light).
double unpolarizedChainFactor(const HudParams& p, double cosI);

/// The state's factor for light polarized at `degFromS` (0: s, 90: p) as the LCD leaves it,
/// with the HUD's windshield and film and without sunglasses.
double linearStateChainFactor(const HudParams& p, double cosI, double degFromS);

/// The sunglasses' axis angle from s (towards p, radians) for light leaving the windshield
/// along `toEye` after reflection at a surface of normal n; NaN without sunglasses, or where
/// the axis lies along the ray.
double sunglassesAngle(const HudParams& p, Vec3d toEye, Vec3d n);

/// What the sunglasses pass of unpolarized light (the sun, the sky): the mean of their principal
/// transmittances; 1 without sunglasses.
double sunglassesUnpolarizedTransmittance(const HudParams& p);

/// What they pass of unpolarized light leaving the LCD (the sun's reflex off the panel) once
/// the windshield has reflected it, relative to no sunglasses, on the designed central ray.
double sunglassesReflexFactor(const HudParams& p, const HudOptics& o);

/// The LCD's polarization axis (world, across its beam) that puts E at
/// HudParams::pguPolarizationDeg from s at the windshield on the designed central ray:
/// the E field there carried back through the concave and fold mirrors (a mirror reflects
/// the field vector as it reflects directions).
Vec3d pguPolarizationAxis(const HudOptics& o, const HudParams& p);

}  // namespace imphoton::hud
