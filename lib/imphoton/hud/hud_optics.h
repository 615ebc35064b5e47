#pragma once
// The HUD's optical layout, designed from HudParams: the eye's look-down ray is followed back
// through the windshield (plane), the concave projection mirror (sphere) and the fold mirror
// (plane) to the LCD. The concave mirror's radius follows from the mirror equation
// 1/s_o - 1/s_i = 1/f with s_o = fold + LCD distance and s_i = the virtual image distance
// behind the mirror (paraxial, on the axis; the off-axis astigmatism of a spherical mirror is
// not corrected — real HUDs use freeform mirrors). Mirror apertures, the dashboard opening and
// the LCD are sized from rays traced through the exact chain from the eyebox over the field
// of view. Impossible parameters are InputErrors naming the key ("hud.optics.fold_distance:").
#include <optional>

#include "imphoton/hud/hud_params.h"

namespace imphoton::hud {

/// A rectangle: centre, unit axes and half extents.
struct Rect {
    Vec3d centre, axisU, axisV;
    double halfU = 0, halfV = 0;
    Vec3d normal() const { return cross(axisU, axisV); }
};

struct HudOptics {
    Vec3d eyeCentre, eye;  ///< eyebox centre and the rendering eye
    Vec3d viewDir;         ///< the look-down ray to the centre of the virtual image
    Vec3d windshieldPoint, windshieldNormal;  ///< inner surface, normal to the outside
    double incidenceDeg = 0;                  ///< on the windshield, centre ray
    double windshieldBottomY = 0;             ///< where the inner surface meets the dashboard
    double windshieldTopY = 0;                ///< ... and the roof
    Rect concave;                             ///< aperture in the vertex tangent plane
    Vec3d centreOfCurvature;
    double radiusOfCurvature = 0, focalLength = 0;
    Rect fold;
    Rect pgu;                   ///< axisU = image right, axisV = image up (as seen)
    bool pguMirrored = false;   ///< image right x up points away from the fold mirror
    Rect dashOpening;           ///< in the dashboard's top plane
    double objectDistance = 0;  ///< LCD to concave mirror, unfolded
    double imageDistance = 0;   ///< virtual image behind the concave mirror
    double magnification = 0;   ///< lateral, s_i / s_o
    double dashboardRearY = 0, dashboardFloorZ = 0;
    double hoodFrontY = 0;
    double carCentreX = 0;
};

/// Designs and validates; throws InputError("hud.<key>: ...") for impossible parameters.
HudOptics designOptics(const HudParams& p);

/// A ray followed through windshield (inner-surface reflection), concave mirror and fold
/// mirror to the LCD plane, ignoring apertures.
struct ChainTrace {
    Vec3d onWindshield, onConcave, onFold, onPgu;
    double cosWindshield = 0;  ///< |cos| of the incidence on the windshield
};
std::optional<ChainTrace> traceChain(const HudOptics& o, Vec3d origin, Vec3d dir);

/// Direction from the eyebox centre to the virtual image at angles (right, up) in degrees
/// from the look-down ray.
Vec3d viewDirection(const HudOptics& o, double rightDeg, double upDeg);

/// Reflectance of one air–glass surface of the windshield (the renderer's unpolarised Fresnel,
/// materials/fresnel.h) for an incidence cosine.
double surfaceReflectance(const HudParams& p, double cosI);

/// The luminance factor of the chain for a view ray with windshield incidence cosine cosI:
/// concave R x fold R x windshield reflection, where the slab's reflection is the inner
/// surface's plus the ghost from the outer one, (1 - R)² R (where the two images overlap).
double chainFactor(const HudParams& p, double cosI);

}  // namespace imphoton::hud
