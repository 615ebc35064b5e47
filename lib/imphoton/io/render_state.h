#pragma once
// A run's state on disk, for `imphoton render --resume STATE`: the film's accumulators, the
// phase records, the light-path balance's and the integrator's carried state, and the run's
// identity — what decides its phases (scene, size, method, seed, samples per phase, photon
// settings) but not its limits (time, spp, phases, target), which a resumed run may change.
//
// The format is binary and private to one imphoton build (phase records are stored as their
// bytes): "IMPHOTON-STATE\n", a format number and the record size, the identity and scalars as
// JSON, then the arrays in the machine's byte order. Written to a temporary file and renamed,
// so a run killed while writing keeps the previous state.
#include <string>
#include <utility>
#include <vector>

#include "imphoton/render/renderer.h"

namespace imphoton::io {

/// Ordered (key, value) pairs naming what decides the run's phases.
using RunIdentity = std::vector<std::pair<std::string, std::string>>;

/// The identity of a run of `settings` on an image of width x height whose scene file reads
/// `sceneText` (hashed, so that an edited scene file is not resumed by mistake; meshes and maps
/// it loads are not hashed). `method` is the method the run uses (after "auto").
RunIdentity runIdentity(const RenderSettings& settings, const std::string& method, int width,
                        int height, const std::string& sceneText);

void writeRenderState(const std::string& path, const RenderResult& r, const RunIdentity& id);

/// Reads a state written by writeRenderState for a run of identity `expected`. Throws InputError
/// naming the file: not a state file, written by another imphoton build, truncated, or of another
/// run (naming the first field that differs, with both values).
RenderResult readRenderState(const std::string& path, const RunIdentity& expected);

}  // namespace imphoton::io
