#pragma once
// Discomfort and disability glare from a fisheye luminance image (cd/m²), with the view
// direction at the image centre and image up as up.
//  - Glare sources: pixels above a threshold (a fixed luminance, or a factor times the mean
//    image luminance), merged into sources by 8-connected components (OpenCV).
//  - Ev: vertical eye illuminance, sum of L cos(theta) dOmega.
//  - DGP: Wienold & Christoffersen 2006 (Energy and Buildings 38:743), with evalglare's
//    low-light correction below 1000 lx.
//  - UGR: CIE 117-1995, background Lb = (Ev - E_dir) / pi (CIE, evalglare default).
//  - DGI: Hopkinson / Cornell, as evalglare computes it.
//  - Position index: Guth (IES) above the line of sight, Iwata (CIE 2010) below; capped at 16.
//  - Veiling luminance: the CIE general disability glare equation (CIE 135/1-6:1999,
//    CIE 146:2002) with age A and eye pigmentation p, summed over the source pixels.
#include <string>
#include <vector>

#include "imphoton/analysis/fisheye.h"

namespace imphoton::analysis {

struct LuminanceImage {
    int width = 0, height = 0;
    std::vector<float> Y;  ///< cd/m², row-major from the top
};

/// A glare source the image does not hold — the solar disc, rendered without it
/// (SceneDescription::cameraSeesSunDisc) — added with its true luminance and solid angle, so
/// that a disc smaller than a pixel counts as the source it is: in Ev, the veiling luminance,
/// DGP, UGR and DGI, with no luminance cap and no energy spread over a pixel.
struct DiscSource {
    Vec3d direction;  ///< camera frame (x right, y up, z view), toward the disc
    double luminanceCdM2 = 0;
    double solidAngleSr = 0;
};

struct GlareOptions {
    Projection projection = Projection::Equidistant;
    double fovDeg = 180;
    double thresholdCdM2 = 2000;  ///< fixed threshold (evalglare's default) unless factor > 0
    double thresholdFactor =
        0;  ///< > 0: threshold = factor * mean luminance of the image (or task zone)
    /// Task zone (evalglare -t): a disk of the image, centre and radius in pixels; when set,
    /// the threshold is thresholdFactor (default 5) times its mean luminance.
    bool hasTaskZone = false;
    double taskX = 0, taskY = 0, taskRadiusPx = 0;
    double ageYears = 25;
    double pigmentation = 1.0;  ///< 0 very dark eyes ... 1.2 very light blue
    /// Sources added to the image's (each its own source; ignored outside the field of view).
    std::vector<DiscSource> discs;
};

struct GlareSource {
    double luminanceCdM2 = 0;  ///< solid-angle-weighted mean
    double solidAngleSr = 0;
    Vec3d direction;  ///< camera frame: x right, y up, z view
    double positionIndex = 1;
    int pixels = 0;  ///< 0 for a DiscSource
};

struct GlareResult {
    double evLx = 0, directEvLx = 0, backgroundCdM2 = 0;
    double dgp = 0, ugr = 0, dgi = 0;
    double veilingLuminanceCdM2 = 0;
    double thresholdCdM2 = 0;
    double taskLuminanceCdM2 = 0;  ///< mean over the task zone, 0 without one
    std::vector<GlareSource> sources;
};

/// Throws InputError for an empty image, negative or non-finite pixels, or a bad option
/// (a disc of negative or non-finite luminance or solid angle).
GlareResult analyseGlare(const LuminanceImage& img, const GlareOptions& opt);

/// The standard error of Ev from per-pixel standard errors of the luminance (an image of the
/// same geometry), the pixels' errors independent: sqrt(sum (se cos(theta) dOmega)²). The
/// discs of `opt` are exact and add nothing.
double eyeIlluminanceStdErr(const LuminanceImage& stdErr, const GlareOptions& opt);
/// Guth / Iwata position index for a source direction in the camera frame.
double positionIndex(Vec3d d);
/// CIE general disability glare: L_v / E for a source at angle thetaDeg (0.1°..100°).
double veilingFactor(double thetaDeg, double ageYears, double pigmentation);
/// DGP from its ingredients (sum over sources of L² omega / P²), low-light correction included.
double dgpFrom(double ev, double sumL2OmegaOverP2Ev);

}  // namespace imphoton::analysis
