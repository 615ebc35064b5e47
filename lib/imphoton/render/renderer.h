#pragma once
// The phase loop: run phases of the chosen integrator, accumulate them in the film,
// estimate the error after each, and stop on whichever limit comes first — target error,
// time budget, total samples per pixel, or phase count — or on an interrupt request.
#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "imphoton/core/process_team.h"
#include "imphoton/integrators/method.h"
#include "imphoton/render/film.h"

namespace imphoton {

struct RenderSettings {
    std::string method = "auto";  ///< "auto" or a method's name (render/method_registry.h)
    double timeS = 0;             ///< wall-time budget; 0 = none
    double targetError = 0;       ///< stop when Film::totalRelativeError() <= this; 0 = none
    int spp = 0;                  ///< total samples per pixel; 0 = none
    int phases = 0;               ///< phase count; 0 = none
    int samplesPerPhase = 4;      ///< samples per pixel in one phase
    int minPhases = 4;            ///< before trusting the error estimate for stopping
    uint64_t seed = 1;
    /// Phase k of this run draws the random stream of phase phaseOffset + k * phaseStride:
    /// P cooperating processes with offsets 0..P-1 and stride P together render exactly
    /// the phases of one run with P times as many (their films merge with Film::merge).
    /// Exactly so with fixed light paths per phase; with the photon methods' balance each process
    /// balances its own phases (still unbiased, but not the single run's image).
    uint32_t phaseOffset = 0;
    uint32_t phaseStride = 1;
    /// Processes rendering this run together (core/process_team.h); null: this one alone.
    /// Only the leader's (rank 0's) result holds the film and the phases.
    std::shared_ptr<const ProcessTeam> team;
    int threads = 0;        ///< 0 = all cores
    int maxDepth = 16384;   ///< a safety net only: Russian roulette ends paths
    PhotonSettings photon;  ///< pm and cpim
    /// Carry polarization even where nothing in the scene asks for it (render.polarization
    /// "on"): glass alone then polarizes as it does physically. Read when the scene is built
    /// (SceneDescription::forcePolarized).
    bool polarization = false;
    /// The memory a phase's photon maps may take (pm, cpim), in bytes; < 0: 80 % of the
    /// machine's physical memory less the image's. A phase whose maps would not fit is refused
    /// before it runs (light paths fixed) or gets fewer light paths (balanced, with a warning);
    /// a light pass that outgrows it anyway stops and refuses (MapGrowthGuard).
    double mapMemoryBytes = -1;
    /// Optional reference luminance (cd/m², row-major, same size as the image): each phase
    /// record then carries the true error against it.
    std::shared_ptr<const std::vector<float>> referenceY;
    /// Optional standard error of referenceY (same layout): the records then also carry the
    /// relMSE with the reference's own noise taken out.
    std::shared_ptr<const std::vector<float>> referenceStdErr;
    /// Optional region of the image (same layout, non-zero inside): the records then also
    /// carry the true error over its pixels alone (a HUD's symbol or bright spot, where the
    /// light the methods differ on lands). Needs referenceY.
    std::shared_ptr<const std::vector<uint8_t>> referenceRegion;
    /// With a reference: also stop once the true mean relative error is at most this (0 = off),
    /// over the region too when there is one; for time-to-error measurements.
    double referenceTarget = 0;
};

/// The checks of render settings, with the scene file's key paths in the message:
/// "render.time: must be >= 0 seconds". Throws InputError. render() makes them too.
void checkRenderSettings(const RenderSettings& s);

struct PhaseRecord {
    int phase = 0;     ///< 1-based
    double timeS = 0;  ///< wall time since the render started
    double phaseTimeS = 0;
    /// The image's estimated relative error (Film::totalRelativeError): its noise part
    /// (Film::relativeError) and, for pm and cpim, its density-estimation bias part
    /// (Film::relativeBias); estimatedError² = noiseError² + biasError².
    double estimatedError = 0;
    double noiseError = 0, biasError = 0;
    double fractionAboveTarget = 0;
    int samplesPerPixel = 0;  ///< cumulative
    /// Against RenderSettings::referenceY (NaN without one), over pixels whose reference is
    /// > 0: mean of |I - R| / R, and relMSE = mean of (I - R)² / (R² + eps²), eps = 1% of
    /// the mean reference luminance.
    double referenceError = std::numeric_limits<double>::quiet_NaN();
    double referenceRelMse = std::numeric_limits<double>::quiet_NaN();
    /// referenceError over RenderSettings::referenceRegion's pixels alone (NaN without one).
    double referenceRegionError = std::numeric_limits<double>::quiet_NaN();
    /// referenceRelMse less the reference's own share, mean of se_R² / (R² + eps²): since
    /// E[(I - R)²] = E[(I - T)²] + se_R² for a reference R independent of the image I and
    /// unbiased for the truth T, an unbiased estimate of the image's own relMSE (noise and
    /// bias) that does not level off at the reference's noise. Needs referenceStdErr.
    double referenceRelMseExcess = std::numeric_limits<double>::quiet_NaN();
    PhaseStats stats;
    /// pm or cpim with light paths auto (render/light_path_balance.h), after this phase: the camera
    /// side's relative variance per camera sample, the light side's per light path, and the
    /// optimal N_L / N_E they give (NaN when not balancing).
    double cameraVariance = std::numeric_limits<double>::quiet_NaN();
    double lightVariance = std::numeric_limits<double>::quiet_NaN();
    double optimalLightRatio = std::numeric_limits<double>::quiet_NaN();
};

/// What the phases of a plan block share (planBlockEnd): pm's and cpim's light paths (0: the
/// settings') and the integrator's carried state (Integrator::carriedAfter).
struct BlockPlan {
    uint64_t lightPaths = 0;
    std::vector<int64_t> carried;
};

/// The phase after the plan block of phase `phase` (0-based): the blocks are phases 0, 1,
/// 2-3, 4-7, ... 32-63, then 64 phases each. A block's plan is decided from the phases
/// before it (the light-path balance and the carried state take in every phase, in order,
/// but act at the next block), so that its phases can be rendered at once, by as many ranks,
/// and give the same image whatever their number. Short early blocks let the balance adapt
/// quickly; long late ones keep 64 ranks busy.
uint32_t planBlockEnd(uint32_t phase);

struct RenderResult {
    Film film;
    std::string method;
    std::string methodReason;
    /// Why polarized transport is on (scene/scene.h TransportAnalysis); empty: scalar.
    std::string polarization;
    std::string stopReason;
    std::vector<PhaseRecord> phases;
    std::vector<PassInfo> passes;
    uint64_t droppedSamples = 0;
    uint64_t truncatedPaths = 0;
    double totalTimeS = 0;
    /// What the user should know about the numbers (e.g. errorRiseWarning).
    std::vector<std::string> warnings;
    /// After the last phase: the light-path balance's and the integrator's carried state, so
    /// that render() can go on from this result (resume) exactly as the run would have.
    std::vector<double> balanceState;
    std::vector<int64_t> integratorState;
    BlockPlan blockPlan;  ///< the plan of the last phase's block
    /// Phases of this result rendered by an earlier process (0 unless resumed).
    int resumedPhases = 0;
    /// With a team: the bytes the leader sent (round plans) and received (phase images).
    uint64_t bytesBetweenRanks = 0;
};

/// A warning when the noise part of the estimated error has risen well above (1.5 x) the
/// lowest it reached from phase 8 on: rare, very bright paths arrived late (a heavy-tailed
/// estimate, such as sunlight through specular optics in a path tracer), so a shorter run
/// would have under-reported its error. (A bias part that the phases resolve late is no such
/// sign.) Empty when the error behaved.
std::string errorRiseWarning(const std::vector<PhaseRecord>& phases);

/// Interrupt flags, typically set from a SIGINT handler: `stop` ends the render after the
/// running phase; `abort` also abandons the running phase (its samples are discarded).
struct InterruptFlags {
    std::atomic<bool> stop{false};
    std::atomic<bool> abort{false};
};

using PhaseCallback = std::function<void(const RenderResult&, const RenderSettings&)>;

/// Throws InputError on inconsistent settings (e.g. an unknown method).
/// With `resume` (the result of an earlier run of the same scene and settings, typically read
/// back from a state file: io/render_state.h), the run goes on from there: its phases,
/// film and time count toward the limits, and the image after P phases in all is bit for bit
/// the one an uninterrupted run of P phases gives.
RenderResult render(const Scene& scene, const RenderSettings& settings,
                    InterruptFlags* interrupt = nullptr, const PhaseCallback& onPhase = {},
                    const RenderResult* resume = nullptr);

/// A phase's photon maps, estimated before it runs: bytes per light path (measured by the last
/// phase — all of its maps' bytes, cpim's imphotons too, so on the safe side — else about one
/// 32-byte photon record each) times the light paths. Throws InputError with the numbers when a
/// fixed number of light paths cannot fit in `budgetBytes`; returns the light paths that fit
/// otherwise (== lightPaths when they all do).
struct MapMemory {
    double bytesPerLightPath = 32;
    bool measured = false;
};
uint64_t lightPathsThatFit(uint64_t lightPaths, bool fixed, const MapMemory& m, double budgetBytes);

/// Seconds still needed by the limit that will end the run first (negative: unknown).
double estimateRemaining(const RenderResult& r, const RenderSettings& s);

}  // namespace imphoton
