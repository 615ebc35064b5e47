#pragma once
// The sun-load map of a head-up display: the illuminance the direct solar beam brings onto
// the LCD (sunload.h) for every sun direction in the vehicle frame — azimuth from straight
// ahead, clockwise seen from above, 0–360°, by elevation 0–90° — with its error per cell,
// the concentration E_lcd / E_normal, and the luminance the sun-lit panel adds to the virtual
// image through the panel's own diffuse reflectance (the washed-out HUD).
//
// The map is the HUD design's: the car and its optics from the scene's "hud" block, without
// the world's objects (ground, buildings), whose shade belongs to a place, not to the HUD.
#include <atomic>
#include <functional>
#include <memory>

#include "imphoton/core/process_team.h"
#include "imphoton/hud/hud_build.h"
#include "imphoton/sun/sunload.h"
#include "imphoton/sun/sunload_estimators.h"

namespace imphoton::sun {

/// Luminous efficacy of the direct solar beam that turns lx into W/m²: 95 lm/W (IES Lighting
/// Handbook; 90–105 lm/W as air mass varies). Outputs state it.
inline constexpr double kBeamEfficacyLmPerW = 95;

/// The HUD's LCD as a receiver, in the render coordinates of a scene built with the HUD.
struct HudLcd {
    Receiver lcd;
    Aim aim;  ///< the dashboard opening: every path to the LCD enters the housing there
    /// Virtual-image luminance per LCD illuminance (cd/m² per lx): the optics' luminance
    /// factor at the centre ray times the panel's diffuse reflectance over pi.
    double reflexPerLx = 0;
    double binSizeMm = 0;  ///< the LCD bins' size, on which the peak is found
};

/// The LCD of `hud` for a scene whose render-coordinate origin is `origin`
/// (Scene::origin()), with bins of about binMm. Any scene built with the HUD will do: the
/// HUD alone (makeHudSunload) or a whole condition's, its shade included.
HudLcd hudLcd(const hud::HudBuild& hud, Vec3d origin, double binMm = 2.5);

/// The HUD alone and its LCD.
struct HudSunload : HudLcd {
    std::unique_ptr<Scene> scene;  ///< the car and its optics only
};

/// Builds the HUD alone from a scene with a built "hud" block. Bins of about binMm.
HudSunload makeHudSunload(const SceneDescription& scene, const hud::HudBuild& hud,
                          double binMm = 2.5);

/// The vehicle-frame direction toward a sun at azimuth (from straight ahead, clockwise seen
/// from above) and elevation, degrees.
Vec3d vehicleSunDirection(double azimuthDeg, double elevationDeg);

struct SunloadCell {
    double azimuthDeg = 0, elevationDeg = 0;
    double normalLx = 0;  ///< clear-sky direct normal illuminance at that elevation
    ReceiverLoad load;    ///< concentrations: LCD illuminance per unit normal illuminance
};

struct SunloadMapSettings {
    double azimuthStepDeg = 5, elevationStepDeg = 5;
    /// Total time: rounds of photonsPerRound per cell until it is spent (at least two rounds,
    /// the renderer's rule: core/stopwatch.h).
    double timeS = 60;
    uint64_t photonsPerRound = 20000;
    uint64_t seed = 1;
    /// How the flux on the LCD is estimated (sunload_estimators.h): the caustic photons by
    /// default, or path tracing from the LCD, the benchmark's reference (photonsPerRound is
    /// then its paths per round).
    const SunloadEstimator* estimator = sunloadEstimators().front();
    /// The clear-sky beam (sky/daylight.h) that turns concentrations into lx.
    int dayOfYear = 172;
    double turbidity = 2.5, pressureMbar = 1013.25;
};

struct SunloadMap {
    int nAzimuth = 0, nElevation = 0;
    std::vector<SunloadCell> cells;  ///< cells[e * nAzimuth + a]
    size_t worst = 0;                ///< the cell of the highest peak concentration
    int rounds = 0;
    double timeS = 0;
    uint64_t photonsPerCell = 0;
};

/// Throws InputError for a step that is not in (0, 90] (elevation) or (0, 360] (azimuth).
/// onRound(rounds done, seconds so far) after every round; `stop` (may be null) ends the map
/// after the running round. With a `team` (core/process_team.h) its ranks trace the cells in
/// turn, the leader's clock and `stop` end the rounds, and the leader's map is the one a
/// single process makes of as many rounds (the other ranks' has no loads).
SunloadMap sunloadMap(const HudSunload& h, const SunloadMapSettings& s,
                      const std::function<void(int, double)>& onRound = {},
                      const std::atomic<bool>* stop = nullptr, const ProcessTeam* team = nullptr);

}  // namespace imphoton::sun
