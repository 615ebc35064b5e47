#pragma once
// cpim's steps 1 and 2: light paths traced through delta events to their first non-delta hit
// y_f, whose ray state is kept for the continuation (step 5); the hits reached after at least
// one delta event are the caustic photons, whose map is built per octave of gather radius.
#include <array>
#include <cstdint>
#include <vector>

#include "imphoton/core/rng.h"
#include "imphoton/integrators/cpim/cpim_camera.h"
#include "imphoton/integrators/cpim/light_guide.h"
#include "imphoton/integrators/integrator.h"
#include "imphoton/maps/photon_map.h"

namespace imphoton {

/// A forward ray stopped at its first non-delta hit (step 1), continued in step 5. The
/// random stream travels with it, so the continuation is the same path whatever the thread
/// that runs it. About 150 bytes.
struct ForwardState {
    SurfaceHit hit;
    Vec3 d;
    Rgb beta;
    Pcg32 rng;
    /// The line the path left its light along, when that light is at infinity (else lineD is
    /// zero): the guide weighs the path by it (light_guide.h).
    Vec3 lineO, lineD;
    bool aimed = false;  ///< from the guide's stream
};

/// What a chunk of consecutive light paths leaves.
struct ForwardChunk {
    PhotonMap caustics;
    std::vector<ForwardState> states;
    uint64_t rays = 0;
};

/// Step 1: light paths 0..nL-1 of the phase in chunks of `chunkSize`, in parallel. Caustic
/// photons when `caustics`, states when `keepStates`.
std::vector<ForwardChunk> traceForward(const Scene& scene, const PhaseContext& ctx, uint64_t nL,
                                       uint64_t chunkSize, bool caustics, bool keepStates);

/// The guide's stream (light_guide.h): light paths 0..nL-1 of the phase aimed at the
/// imphotons, their states only; `bytesUsed` of the maps' memory (PhaseContext::
/// mapMemoryBytes) are already taken.
std::vector<ForwardChunk> traceAimed(const Scene& scene, const PhaseContext& ctx, uint64_t nL,
                                     uint64_t chunkSize, const ImphotonAim& aim, double bytesUsed);
/// The first stream's states from lights at infinity weighed against the guide's stream.
void weighAgainstAim(std::vector<ForwardChunk>* chunks, const ImphotonAim& aim);

/// Step 2's gathering: the chunks' caustic photons into `caustics` and their states into
/// `states`, the even chunks (light-path half 0) first.
struct ForwardHalves {
    uint32_t causticSplit = 0;  ///< caustic photons below this index are from half 0
    size_t stateSplit = 0;      ///< forward states likewise
    std::array<double, 2> pathsInHalf = {0, 0};
    uint64_t rays = 0;  ///< the forward rays traced
};
ForwardHalves collectForward(const std::vector<ForwardChunk>& chunks, uint64_t nL,
                             uint64_t chunkSize, PhotonMap* caustics,
                             std::vector<const ForwardState*>* states);
/// The guide's states put among the first stream's (`states`, split at *stateSplit), each
/// in its light-path half; returns the guide's rays.
uint64_t mergeAimed(const std::vector<ForwardChunk>& aimed, uint64_t nL, uint64_t chunkSize,
                    std::vector<const ForwardState*>* states, size_t* stateSplit);

/// Step 2's map: gather radii follow the camera path length, so the grids span the radius at
/// the nearest photon's distance from the camera to that at four times the farthest's (paths
/// through mirrors are longer than the straight distance).
void buildCausticMap(PhotonMap* caustics, Vec3 cameraPosition, const RadiusRule& radii,
                     float causticFactor);

}  // namespace imphoton
