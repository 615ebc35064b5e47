#pragma once
// The HUD's virtual image as seen from every point of the eyebox, by deterministic tracing of
// the specular chain (chain_aim.h): for a grid of eye points and, from each, a grid of LCD
// points —
//  - image vergence from neighbouring rays (the eye moved ±2 mm across the line of sight,
//    horizontally and vertically): virtual image distances, astigmatism in dioptres;
//  - look-down angle of the image centre, the look-over angle (the sight line grazing the
//    dashboard's front edge or the hood) and the horizontal and vertical field of view;
//  - static distortion: the image points' directions against the ideal rectilinear grid (a
//    pinhole view of the LCD's grid scaled to the image, fitted by least squares in the
//    tangent plane of the designed line of sight), max and RMS, and smile, keystone, rotation
//    and anamorphic (aspect) error as defined in eyebox_optics.cpp;
//  - the luminance factor per image point (mirror reflectances x the windshield's Fresnel
//    reflectance there) and its uniformity;
//  - the ghost: the windshield's second-surface image of each point, its angular separation
//    and its luminance relative to the primary (unpolarised light, and s and p apart);
//  - binocular disparity of two eyes an IPD apart about the eye point: convergence against a
//    point at the designed distance, and dipvergence.
// Across the eyebox: how far image points move per 10 mm of eye movement (all of it, and after
// removing the image centre's own parallax: dynamic distortion), the spread of distance and
// look-down.
#include <optional>
#include <string>
#include <vector>

#include "imphoton/hud/chain_aim.h"

namespace imphoton::hud {

struct EyeboxSettings {
    int eyeboxColumns = 3, eyeboxRows = 3;  ///< eye points across x by z
    int imageColumns = 9, imageRows = 5;    ///< LCD points per eye point
    double ipd = 0.065;                     ///< interpupillary distance, m
};

/// Checks the settings against the HUD; InputError naming the command-line flag.
void checkEyeboxSettings(const EyeboxSettings& s, const HudParams& p);

/// Comfort limits for binocular viewing of a HUD symbol, mrad: horizontal disparity between
/// the divergent and convergent thresholds Genco (1983) measured for HUD-windscreen systems,
/// vertical disparity (dipvergence) under the 1 mrad commonly used for binocular displays.
struct BinocularLimits {
    double divergenceMrad = 1.2, convergenceMrad = 2.6, dipvergenceMrad = 1.0;
};

struct ImagePointOptics {
    LcdPoint lcd;
    int column = 0, row = 0;  ///< column 0 = image left, row 0 = image top
    bool traced = false;      ///< the chain lands on it from this eye point
    bool vignetted = false;   ///< traced, but outside a mirror, the dashboard opening or glass
    Vec3d dir;                ///< from the eye
    double azimuthDeg = 0, elevationDeg = 0;  ///< vehicle frame: right and up positive
    double tanX = 0, tanY = 0;  ///< tangent-plane coordinates about the designed line of sight
    double vergenceHDpt = 0, vergenceVDpt = 0;  ///< < 0: a virtual image -1/V away
    double luminanceFactor = 0;
    double distortionMrad = 0;            ///< from the fitted ideal grid
    double idealTanX = 0, idealTanY = 0;  ///< that grid's point
    std::optional<double> ghostSeparationArcmin, ghostRatio, ghostRatioS, ghostRatioP;
    double ghostTanX = 0, ghostTanY = 0;
    std::optional<double> disparityMrad, dipvergenceMrad;  ///< binocular
};

struct EyePointOptics {
    std::string name;
    Vec3d position;
    int column = 0, row = 0;               ///< column 0 = eyebox left, row 0 = top
    std::vector<ImagePointOptics> points;  ///< row-major
    // The image centre (LCD centre) from this eye point:
    double vergenceHDpt = 0, vergenceVDpt = 0, astigmatismDpt = 0;
    std::optional<double> vidHM, vidVM, vidM;  ///< none: the image lies beyond infinity
    double lookDownDeg = 0, lookOverDeg = 0, lowestLookDownDeg = 0;
    bool imageAboveHood = false;
    double fovHDeg = 0, fovVDeg = 0;
    double distortionMaxMrad = 0, distortionRmsMrad = 0;
    double smileMrad = 0, keystonePercent = 0, rotationMrad = 0, anamorphicPercent = 0;
    double luminanceFactorCentre = 0, luminanceFactorMin = 0, luminanceFactorMax = 0,
           luminanceUniformity = 0;
    std::optional<double> ghostSeparationCentreArcmin, ghostSeparationMaxArcmin, ghostRatioCentre,
        ghostRatioCentreS, ghostRatioCentreP;
    Vec3d headCentre;  ///< the binocular pair's centre (moved inwards to keep both eyes inside)
    std::optional<double> convergenceCentreMrad, disparityMinMrad, disparityMaxMrad,
        dipvergenceMaxMrad;
    int tracedPoints = 0, vignettedPoints = 0;
};

struct EyeboxOptics {
    EyeboxSettings settings;
    BinocularLimits limits;
    std::vector<EyePointOptics> eyes;  ///< row-major, top row first
    double vidMinM = 0, vidMaxM = 0, lookDownMinDeg = 0, lookDownMaxDeg = 0;
    double imageMotionMaxMradPer10mm = 0, dynamicDistortionMaxMradPer10mm = 0;
    std::optional<double> disparityMinMrad, disparityMaxMrad, dipvergenceMaxMrad;
    bool binocularWithinLimits = false;
};

EyeboxOptics analyseEyebox(const HudParams& p, const HudOptics& o, const EyeboxSettings& s);

}  // namespace imphoton::hud
