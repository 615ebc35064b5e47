#pragma once
// The convergence log: one JSON object per run with the method, the passes that ran and
// why, and one record per phase (wall time, estimated error, paths, rays, dropped samples).
#include <string>

#include "imphoton/render/renderer.h"

namespace imphoton::io {

struct LogContext {
    std::string scenePath;
    std::string outputPath;
    int width = 0, height = 0;
    size_t triangles = 0;
    size_t lights = 0;
};

std::string convergenceLogJson(const RenderResult& r, const RenderSettings& s,
                               const LogContext& ctx);
/// Writes atomically (temporary file + rename).
void writeConvergenceLog(const std::string& path, const RenderResult& r, const RenderSettings& s,
                         const LogContext& ctx);

}  // namespace imphoton::io
