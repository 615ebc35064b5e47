#pragma once
// The rendering methods and what the rest of imphoton asks of them: each integrator declares
// its Method (name, factory, the render settings it reads, the passes a scene needs of it and
// why, its statistics for the log), and the registry (render/method_registry.h) lists them. The
// renderer, the scene file, the convergence log, the command line, the study and the VTK
// layer ask the registry; none of them compares method names.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "imphoton/integrators/integrator.h"

namespace imphoton {

/// One pass of a method and whether it ran, for the log ("which passes ran and why").
struct PassInfo {
    std::string name;
    bool ran = true;
    std::string reason;
};

/// One per-phase statistic for the log: a key ("photons", or "steps.forward_s" for a member
/// of the phase's "steps" object) and its value.
struct PhaseStat {
    std::string key;
    std::variant<uint64_t, double, bool> value;
};

struct Method {
    std::string_view name;         ///< as in the scene file and on the command line: "pt"
    std::string_view description;  ///< for --help: "path tracer"
    std::unique_ptr<Integrator> (*make)();
    /// The "render" keys it reads beyond the stopping rule, samples, seed and depth.
    std::vector<std::string_view> settings;
    /// Its light paths per phase can be balanced against the camera samples (0 = auto).
    bool balancesLightPaths = false;
    /// The passes a scene with this transport needs of it under these settings, and why the
    /// others are skipped.
    std::vector<PassInfo> (*passes)(const TransportAnalysis& t, const PhotonSettings& p);
    /// Its statistics of one phase, after the ones every method has (paths, rays, ...);
    /// `phaseTimeS` is the phase's wall time.
    std::vector<PhaseStat> (*phaseStats)(const PhaseStats& s, double phaseTimeS);
};

}  // namespace imphoton
