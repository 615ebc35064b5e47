#pragma once
// Integrators compute one phase = one independent estimate of the image (SmallVCM's
// "iteration"), deterministic in (seed, phase) whatever the number of threads. The render
// loop (render/renderer.h) averages phases and estimates the error from their spread.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/scene/scene.h"

namespace imphoton {

struct PhaseContext {
    uint64_t seed = 1;
    uint32_t phase = 0;
    int samplesPerPixel = 4;
    int maxDepth = 16384;  ///< safety limit; Russian roulette ends paths long before it
    /// Polled between rows; when set the phase is abandoned and its result discarded.
    const std::atomic<bool>* abort = nullptr;
};

struct PhaseStats {
    uint64_t paths = 0;
    uint64_t rays = 0;            ///< intersection + occlusion queries
    uint64_t droppedSamples = 0;  ///< NaN, Inf or negative samples set to zero
    uint64_t truncatedPaths = 0;  ///< paths that reached maxDepth
    bool aborted = false;
};

/// The phase image: mean over the phase's samples for every pixel (row-major, top first).
struct PhaseImage {
    int width = 0, height = 0;
    std::vector<Rgb> pixels;
};

class Integrator {
  public:
    virtual ~Integrator() = default;
    virtual std::string name() const = 0;
    virtual PhaseStats runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) = 0;
};

/// The only factory: "pt" for now; the photon methods join in later.
std::unique_ptr<Integrator> makeIntegrator(const std::string& method);

}  // namespace imphoton
