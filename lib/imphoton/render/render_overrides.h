#pragma once
// Render settings given on top of a scene file's "render" block: by the command line (render,
// study), by the VTK renderer's properties. One function applies them, so every front end
// means the same by "no override" (a negative number, an empty method).
#include <cstdint>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/render/renderer.h"

namespace imphoton {

struct RenderOverrides {
    std::string method;  ///< empty: the scene's
    double timeS = -1, targetError = -1;
    int spp = -1, phases = -1;
    int samplesPerPhase = -1;  ///< <= 0: the scene's
    int64_t seed = -1;
    int threads = 0;  ///< <= 0: the scene's
    int64_t lightPaths = -1;
    std::string guideLightPaths;  ///< "auto", "true", "false"; empty: the scene's
};

/// Applies every override that is set; the result is checked (checkRenderSettings).
inline void applyOverrides(const RenderOverrides& o, RenderSettings* s) {
    if (!o.method.empty()) s->method = o.method;
    if (o.timeS >= 0) s->timeS = o.timeS;
    if (o.targetError >= 0) s->targetError = o.targetError;
    if (o.spp >= 0) s->spp = o.spp;
    if (o.phases >= 0) s->phases = o.phases;
    if (o.samplesPerPhase > 0) s->samplesPerPhase = o.samplesPerPhase;
    if (o.seed >= 0) s->seed = static_cast<uint64_t>(o.seed);
    if (o.threads > 0) s->threads = o.threads;
    if (o.lightPaths >= 0) s->photon.lightPathsPerPhase = static_cast<uint64_t>(o.lightPaths);
    if (!o.guideLightPaths.empty()) {
        const std::optional<LightGuide> g = lightGuideOf(o.guideLightPaths);
        if (!g)
            throw InputError("guide light paths: must be auto, true or false, got '" +
                             o.guideLightPaths + "'");
        s->photon.guideLightPaths = *g;
    }
    checkRenderSettings(*s);
}

}  // namespace imphoton
