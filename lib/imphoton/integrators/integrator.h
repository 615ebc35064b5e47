#pragma once
// Integrators compute one phase = one independent estimate of the image (SmallVCM's
// "iteration"), deterministic in (seed, phase) whatever the number of threads. The render
// loop (render/renderer.h) averages phases and estimates the error from their spread.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/scene/scene.h"

namespace imphoton {

/// cpim: whether light paths from lights at infinity are also aimed at the imphotons
/// (integrators/cpim/light_guide.h); Auto, the default, leaves it off (measured slower).
enum class LightGuide : uint8_t { Auto, On, Off };
/// The words of the scene file and the command line for a LightGuide: "auto", "true", "false".
inline const char* lightGuideWord(LightGuide g) {
    return g == LightGuide::On ? "true" : g == LightGuide::Off ? "false" : "auto";
}
/// The LightGuide a word names; nullopt for any other word.
inline std::optional<LightGuide> lightGuideOf(std::string_view word) {
    for (LightGuide g : {LightGuide::Auto, LightGuide::On, LightGuide::Off})
        if (word == lightGuideWord(g)) return g;
    return std::nullopt;
}

/// Settings of the photon methods (pm, cpim). Radii are footprint based: a pixel's angular
/// size times the unfolded path length from the camera times a factor, shrunk from phase to
/// phase by the progressive schedule r_k² = r_0² prod_{j<k} (j + alpha) / (j + 1).
struct PhotonSettings {
    /// Light paths per phase. 0 = auto: the render loop balances them against the camera
    /// samples from the measured variance and cost of each side (render/light_path_balance.h)
    /// and puts each phase's count here; an integrator called with 0 uses N_L = N_E.
    uint64_t lightPathsPerPhase = 0;
    float radiusFactor = 2.f;          ///< pm: gather radius in pixel footprints
    float imphotonRadiusFactor = 1.f;  ///< cpim: imphoton radius in pixel footprints
    float causticRadiusFactor = 2.f;   ///< caustic gather radius in pixel footprints
    float alpha = 2.f / 3.f;           ///< progressive radius reduction (Knaus & Zwicker 2011)
    int mergeDepth = 2;                ///< cpim: store the imphoton at this diffuse vertex (>= 2)
    /// cpim: path-space filter radius at the first vertex in pixel footprints; 0 = off
    /// (integrators/cpim/first_vertex_filter.h).
    float filterRadiusFactor = 3.f;
    LightGuide guideLightPaths = LightGuide::Auto;  ///< cpim: render.guide_light_paths
};

struct PhaseContext {
    uint64_t seed = 1;
    uint32_t phase = 0;
    int samplesPerPixel = 4;
    int maxDepth = 16384;  ///< safety limit; Russian roulette ends paths long before it
    /// Polled between rows; when set the phase is abandoned and its result discarded.
    const std::atomic<bool>* abort = nullptr;
    PhotonSettings photon;
    /// The memory a phase's photon records may take (pm, cpim), bytes; 0: no limit. A light
    /// pass that passes it stops and the phase throws InputError (MapGrowthGuard).
    double mapMemoryBytes = 0;
    /// The phase's place in the run (0-based), whatever its random stream (`phase`).
    uint32_t index = 0;
    /// What the integrator carries from earlier phases (Integrator::carriedAfter), as the
    /// render loop decided it for this phase; empty: the integrator's initialCarried().
    std::vector<int64_t> carried;
};

/// The cost of testing one map candidate (a photon near a camera vertex, an imphoton near a
/// light hit) in units of one ray query, for the counted costs of PhaseStats. Checked against
/// the timed steps on the glass sphere: counted light/camera cost 0.19 against 0.25 timed
/// (BENCHMARKS.md "pm and cpim: light paths balanced per phase").
inline constexpr double kMapCandidateCost = 0.1;

struct PhaseStats {
    uint64_t paths = 0;
    uint64_t rays = 0;            ///< intersection + occlusion queries
    uint64_t droppedSamples = 0;  ///< NaN, Inf or negative samples set to zero
    uint64_t truncatedPaths = 0;  ///< paths that reached maxDepth
    uint64_t lightPaths = 0;      ///< emitted light paths (N_L)
    uint64_t photons = 0;         ///< photons stored (pm: the single map; cpim: 0)
    uint64_t causticPhotons = 0;  ///< cpim: caustic photons
    uint64_t imphotons = 0;       ///< cpim: imphotons
    uint64_t mapBytes = 0;        ///< memory of all maps of the phase
    uint64_t filterSamples = 0;   ///< cpim: first vertices filtered
    uint64_t filterGroups = 0;    ///< cpim: the filter's records (samples merged per pixel)
    uint64_t filterBytes = 0;     ///< cpim: memory of the filter's records and pixel index
    double forwardS = 0, mapBuildS = 0, backwardS = 0, imphotonBuildS = 0, guideS = 0,
           continuationS = 0, filterS = 0;
    /// pm's and cpim's work in counted units (rays, plus map candidates at
    /// kMapCandidateCost each): the camera side's, and the part that grows with the light
    /// paths.
    double cameraCost = 0, lightCost = 0;
    /// Light-side contributions found (photons gathered, imphoton hits): how much evidence
    /// the light side's variance estimate rests on.
    uint64_t lightEvents = 0;
    /// cpim: the imphotons were starved, the camera paths went on past the merge vertex
    bool cameraContinues = false;
    /// cpim: the phase stored imphotons (and traced the forward rays into them), and the
    /// hits they got
    bool imphotonsStored = false;
    uint64_t imphotonHits = 0;
    /// cpim: the light paths that hit at least one imphoton (of lightPaths): how well the
    /// light side finds what the camera needs
    uint64_t lightPathsReachingImphotons = 0;
    /// cpim: the guide (cpim/light_guide.h) aimed a second stream of light paths at the
    /// imphotons: its spheres, how much denser its paths fall on them
    /// (ImphotonAim::densityGain), the paths it emitted and those of them that hit an
    /// imphoton (counted in the line above too)
    bool guide = false;
    uint64_t guideSpheres = 0;
    double guideDensityGain = 0;
    uint64_t guidedLightPaths = 0;
    uint64_t guidedPathsReachingImphotons = 0;
    bool aborted = false;
};

/// The phase image: mean over the phase's samples for every pixel (row-major, top first).
struct PhaseImage {
    int width = 0, height = 0;
    std::vector<Rgb> pixels;
    /// pm and cpim with at least 2 samples per pixel: 4 luminances per pixel, Q[c][l] at 2 c + l,
    /// the image from the camera samples of parity c and the light paths of parity l alone
    /// (render/light_path_balance.h); their mean is the pixel's luminance. Else empty.
    std::vector<float> quarters;
    /// pm and cpim: per pixel the estimated bias of its luminance (cd/m², signed: positive
    /// when too high) from the density estimates' radii (halfRadiusBias in
    /// integrators/photon_common.h), weighted as the pixel's light. Empty for unbiased methods.
    std::vector<float> bias;
};

/// A rendering method's phase (its name, passes and statistics: method.h).
class Integrator {
  public:
    virtual ~Integrator() = default;
    virtual PhaseStats runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) = 0;

    // What a phase learns for later phases (cpim: whether its imphotons are starved) is not
    // kept in the integrator: the render loop folds it from the finished phases, in phase
    // order, and hands it to later phases in PhaseContext::carried. So a phase depends on
    // the phases before it only through that state, whichever process renders it (a resumed
    // run, ranks under MPI).
    /// The state before the first phase; empty: the integrator carries nothing.
    virtual std::vector<int64_t> initialCarried() const { return {}; }
    /// The state after a finished phase, from the state before it and the phase's statistics.
    virtual std::vector<int64_t> carriedAfter(std::vector<int64_t> carried,
                                              const PhaseStats& phase) const {
        (void)phase;
        return carried;
    }
    /// Throws InputError when a saved state (a resumed run's) does not fit this integrator.
    virtual void checkCarried(const std::vector<int64_t>& carried) const;
};

}  // namespace imphoton
