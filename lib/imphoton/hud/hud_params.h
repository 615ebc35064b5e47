#pragma once
// Parameters of the parametric head-up-display model (the scene file's "hud" block; keys in
// brackets). Vehicle frame: X right, Y forward, Z up, metres, origin on the road below the
// eyebox centre — the frame of an "environment" block with "vehicle_heading_deg".
// Defaults are a conventional windshield HUD (industry-typical values, not a standard): virtual
// image 2.5 m ahead, 6° x 2.5°, 4.5° look-down, windshield raked 30° (about 64° incidence), LCD
// 1000:1.
#include <cmath>
#include <string>

#include "imphoton/core/vec.h"

namespace imphoton::hud {

struct HudParams {
    // The driver: eyebox centre ["eye.position"], the eye's offset in the eyebox
    // (lateral, vertical) ["eye.offset"], and the eyebox size ["eye.eyebox"].
    Vec3d eyePosition{0, 0, 1.2};
    double eyeOffsetX = 0, eyeOffsetZ = 0;
    double eyeboxWidth = 0.13, eyeboxHeight = 0.05;
    // Polarized sunglasses ["eye.sunglasses": true (a vertical axis, ideal), or
    // {"axis": [x, y, z], "transmittance", "extinction_ratio"}]: an analyzer before the eye.
    bool sunglasses = false;
    /// What "eye.sunglasses" (and a study's "observer.sunglasses") may be, for messages.
    static constexpr const char* kSunglassesForms =
        "true, false, an axis [x, y, z] or {\"axis\", \"transmittance\", \"extinction_ratio\"}";
    Vec3d sunglassesAxis{0, 0, 1};
    double sunglassesTransmittance = 1, sunglassesExtinction = INFINITY;

    // The view from the eye ["view.fov_deg" vertical, "view.width", "view.height"].
    double viewFovDeg = 10;
    int viewWidth = 240, viewHeight = 120;

    // The virtual image ["virtual_image.distance" from the eye, "look_down_deg",
    // "fov_deg": [horizontal, vertical]]. 0 = follows from the layout (a flat projection
    // mirror).
    double virtualImageDistance = 2.5;
    double lookDownDeg = 4.5;
    double imageFovHDeg = 6, imageFovVDeg = 2.5;

    // The windshield ["windshield.model": "slab" (thick glass, two parallel surfaces: the ghost
    // image where it physically is), "wedge" (the outer surface tilted by "wedge_mrad" about
    // the horizontal, thicker towards the top, as a wedged PVB interlayer makes it; "auto"
    // finds the angle that collapses the ghost at the eyebox centre) or "coated" (one thin
    // partial reflector, no ghost), "rake_deg" from horizontal, "distance" from the eye along
    // the look-down ray, "thickness" (where the look-down ray meets it), "ior",
    // "reflectance"/"transmittance" of the coated model].
    std::string windshieldModel = "slab";
    double wedgeMrad = 0;
    bool wedgeAuto = false;
    double rakeDeg = 30;
    double windshieldDistance = 0.85;
    double windshieldThickness = 0.00496;
    double windshieldIor = 1.52;
    double combinerReflectance = 0.2, combinerTransmittance = 0.72;
    // A p-reflecting film in the glass, midway between its surfaces, for p-polarized HUDs
    // ["windshield.p_film_reflectance": its reflectance for p light; s light passes it].
    double pFilmReflectance = 0;

    // Projection optics, unfolded from the windshield back to the LCD ["optics.*"]:
    // windshield -> concave mirror ("concave_distance"), concave -> fold mirror
    // ("fold_distance", beam elevation "fold_beam_elevation_deg", heading backwards),
    // fold mirror -> LCD ("pgu_distance", elevation "pgu_beam_elevation_deg", heading
    // forwards); mirror reflectances ("concave_reflectance", "fold_reflectance"); the projection
    // mirror's shape ("concave_shape": "spherical", its radius from the virtual image distance,
    // or "flat", a plane mirror: the virtual image then lies at the unfolded path's length).
    std::string concaveShape = "spherical";
    // The LCD's tilt about its horizontal axis from square to the beam ["optics.pgu_tilt_deg":
    // degrees, positive turns the top edge of the image towards the fold mirror].
    double pguTiltDeg = 0;
    double concaveDistance = 0.32, foldDistance = 0.16, pguDistance = 0.10;
    double foldBeamElevationDeg = -15, pguBeamElevationDeg = -60;
    double concaveReflectance = 0.9, foldReflectance = 0.9;

    // The picture generation unit (LCD) ["pgu.*"]: full-white luminance of the backlit
    // panel "led_luminance" (cd/m²), "contrast_ratio" (black level = 1 / ratio), the symbol
    // picture ("symbols": built-in "speed-arrow", or "image": a file), the panel's diffuse
    // "reflectance" (what sunlight focused on it sends back).
    double ledLuminance = 10000;
    double contrastRatio = 1000;
    std::string symbols = "speed-arrow";
    std::string imagePath;  ///< resolved path, empty = built-in symbols
    double pguReflectance = 0.04;
    // The LCD's polarization, turned so that at the windshield (centre ray) its E field lies
    // pguPolarizationDeg from s (perpendicular to the plane of incidence) towards p
    // ["pgu.polarization": "s" (the usual TFT HUD), "p", "unpolarized" or degrees from s].
    bool pguPolarized = true;
    double pguPolarizationDeg = 0;

    // The car around the driver ["car.*"]: dashboard top height, cabin width, roof height,
    // hood length, the driver's lateral offset from the car's centre line (left-hand drive:
    // the car's centre is to the right), reflectances of dashboard and headliner.
    double dashboardHeight = 0.98;
    double cabinWidth = 1.45;
    double roofHeight = 1.45;
    double hoodLength = 1.1;
    double driverOffset = 0.37;
    double dashboardReflectance = 0.06, headlinerReflectance = 0.35, bodyReflectance = 0.3;
};

}  // namespace imphoton::hud
