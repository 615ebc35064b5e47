#pragma once
// The HUD's optical layout, designed from HudParams: the eye's look-down ray is followed back
// through the windshield (plane), the concave projection mirror (sphere) and the fold mirror
// (plane) to the LCD. The central ray meets the concave mirror obliquely (angle theta), so the
// sphere of radius R has two powers: 2/(R cos theta) in the plane of incidence (tangential) and
// 2 cos theta / R across it (sagittal) — Coddington's equations for a mirror (Kingslake & Johnson,
// Lens Design Fundamentals, ch. 4). R is chosen so that the mean of the two image vergences at
// the eye is that of the asked virtual image distance; the difference between them (the
// astigmatism of an oblique sphere) stays: real HUDs correct it with freeform mirrors. Mirror
// apertures, the dashboard opening and the LCD are sized from rays traced through the exact
// chain from the eyebox over the field of view. Impossible parameters are InputErrors naming
// the key ("hud.optics.fold_distance:").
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
    /// The glass's outer surface (a point on it and its outward normal): parallel to the inner
    /// one for the slab, tilted by the wedge angle for the wedge; unused by the coated model.
    Vec3d outerPoint, outerNormal;
    bool twoSurfaces = true;  ///< slab or wedge: a ghost image exists
    double windshieldIor = 1.52;
    double wedgeMrad = 0;            ///< resolved wedge angle (also when "auto")
    double combinerReflectance = 0;  ///< the coated model's
    Rect concave;                    ///< aperture in the vertex tangent plane
    Vec3d concaveNormal;             ///< at the vertex, towards the centre of curvature
    bool flatConcave = false;        ///< a plane projection mirror (no centre of curvature)
    Vec3d centreOfCurvature;
    double radiusOfCurvature = 0, focalLength = 0;  ///< infinite for the flat mirror
    double concaveIncidenceDeg = 0;                 ///< of the central ray on the concave mirror
    double virtualImageDistance = 0;  ///< designed, from the eyebox centre (dioptric mean)
    Rect fold;
    Rect pgu;                   ///< axisU = image right, axisV = image up (as seen)
    bool pguMirrored = false;   ///< image right x up points away from the fold mirror
    double pguTiltDeg = 0;      ///< from square to the beam (resolved when "auto")
    Rect dashOpening;           ///< in the dashboard's top plane
    double objectDistance = 0;  ///< LCD to concave mirror, unfolded
    double imageDistance = 0;   ///< virtual image behind the concave mirror
    double magnification = 0;   ///< lateral, s_i / s_o
    double dashboardRearY = 0, dashboardFloorZ = 0;
    double hoodFrontY = 0;
    double carCentreX = 0;
};

/// Vergence (dioptres; negative: diverging from a virtual image -1/V away) at the eye of the
/// light from a point `objectDistance` before a mirror of power `power` (2/R, or its oblique
/// value in one plane) that lies `toMirror` from the eye along the unfolded path.
double imageVergenceAtEye(double objectDistance, double toMirror, double power);

/// The sphere's paraxial power 2/R for which the mean of the tangential (power / cos incidence)
/// and sagittal (power x cos incidence) vergences at the eye is -1/imageDistance.
double mirrorPowerForImage(double objectDistance, double toMirror, double incidence,
                           double imageDistance);

/// Designs and validates; throws InputError("hud.<key>: ...") for impossible parameters.
HudOptics designOptics(const HudParams& p);

/// The concave mirror's surface: a point of its vertex tangent plane projected onto it, and
/// the unit normal there (towards the centre of curvature). Plane for the flat mirror.
Vec3d concaveSurfacePoint(const HudOptics& o, Vec3d inTangentPlane);
Vec3d concaveNormalAt(const HudOptics& o, Vec3d onSurface);

/// The two ways light from the LCD reaches the eye by the windshield: reflected by its inner
/// surface (the primary image) or refracted into the glass, reflected by the outer surface and
/// refracted out again (the ghost).
enum class WindshieldPath { Primary, Ghost };

/// A ray followed from the eye through the windshield, concave mirror and fold mirror to the
/// LCD plane, ignoring apertures.
struct ChainTrace {
    Vec3d onWindshield, onConcave, onFold, onPgu;
    Vec3d leavingWindshield;   ///< where the ray leaves the glass towards the mirror
    double cosWindshield = 0;  ///< |cos| of the incidence on the windshield's inner surface
    /// Fraction of the light the windshield passes along this path, for light polarised
    /// perpendicular (s) and parallel (p) to each surface's plane of incidence: R for the
    /// primary, T R' T'' for the ghost (the planes of incidence of the three interfaces coincide
    /// for a slab and nearly so for a wedge). The coated model gives its reflectance for both.
    double windshieldS = 0, windshieldP = 0;
};
std::optional<ChainTrace> traceChain(const HudOptics& o, Vec3d origin, Vec3d dir,
                                     WindshieldPath path = WindshieldPath::Primary);

/// Direction from the eyebox centre to the virtual image at angles (right, up) in degrees
/// from the look-down ray.
Vec3d viewDirection(const HudOptics& o, double rightDeg, double upDeg);

/// Reflectance of one air–glass surface of the windshield (the renderer's unpolarised Fresnel,
/// materials/fresnel.h) for an incidence cosine.
double surfaceReflectance(const HudParams& p, double cosI);

/// The luminance factor of the chain for a view ray with windshield incidence cosine cosI:
/// concave R x fold R x windshield reflection, where the slab's reflection is the inner
/// surface's plus the ghosts, (1 - R)² R / (1 - R²) (the outer surface's and those of the
/// light reflected back and forth in the glass, where the images overlap).
double chainFactor(const HudParams& p, double cosI);

}  // namespace imphoton::hud
