#pragma once
// Path-space filtering at the first non-delta camera vertex (Keller, Dahm and Binder, "Path
// Space Filtering", MCQMC 2014): cpim's step 6 "the image data accumulated at the current
// phase is formed and filtered".
//
// Why: cpim gathers indirect light at the second non-delta vertex x_2, so every camera
// sample's indirect light at x_1 rests on one BSDF sample of the first bounce — the noise
// that the single-map baseline, gathering at x_1, does not have (measured on the glass
// sphere: eight split bounces per sample cut the phases to 5 % from 30 to 5). Filtering
// shares those bounces between the samples whose x_1 lie close together on the same
// surface: for a Lambertian x_1 the light arriving there after the bounce divided by the
// camera throughput and the albedo ("demodulated") is a property of the place, not of the
// sample, and is averaged over the samples within the filter radius (same side, normals
// within ~25°), then multiplied back by the sample's own throughput and albedo. Texture and
// the direct light at x_1 stay sharp; only the light found through the bounce is smoothed.
//
// Consistency: the radius is a pixel footprint times a factor, shrunk phase by phase like
// the photon radii (r² ~ k^(alpha - 1)), so the blur's bias vanishes as the phases add up,
// as pm's does. Samples are filtered only with samples of the same parity in their pixel,
// so that PhaseImage::quarters (camera halves x light halves) still split the variance.
#include <cstdint>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"
#include "imphoton/integrators/integrator.h"
#include "imphoton/integrators/quarter_split.h"

namespace imphoton {

/// A camera sample's pixel index carries the sample's parity in its pixel in this bit
/// (images have fewer than 2^28 pixels): the variance split of PhaseImage::quarters needs it.
inline constexpr uint32_t kSampleParityBit = 1u << 31;

/// One camera sample's first vertex, with what arrived there through the first bounce (per
/// sample, not yet divided by the samples per pixel). 60 bytes.
struct FilterSample {
    Vec3 p;             ///< x_1
    uint32_t nOct;      ///< geometric normal at x_1 on the camera's side (octahedral)
    Rgb modulation;     ///< camera throughput to x_1 times the albedo there
    float radius;       ///< filter radius at x_1
    Rgb total;          ///< all the light found after the bounce
    uint32_t pixel;     ///< pixel index; bit 31: the sample's parity in its pixel
    float cameraLum;    ///< luminance of the part found by the camera side alone
    float lightLum[2];  ///< luminance of the parts from light-path half 0 and half 1
};
static_assert(sizeof(FilterSample) == 60, "filter sample is 60 bytes");

struct FilterCounts {
    uint64_t samples = 0, candidates = 0;
};

/// Filters the samples and adds them to the phase image (out.pixels, mean per pixel: each
/// sample weighs invSpp) and to the quarters. `samples` must be in pixel order; no radius is
/// larger than `footprints` pixel footprints. Deterministic whatever the thread count.
FilterCounts filterFirstVertices(const std::vector<FilterSample>& samples, float footprints,
                                 float invSpp, PhaseImage& out, QuarterSplit& quarters);

}  // namespace imphoton
