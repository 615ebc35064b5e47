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

/// v divided by the modulation m channel by channel; 0 where m is (a channel without
/// throughput says nothing about its light).
inline Rgb demodulate(const Rgb& v, const Rgb& m) {
    auto q = [](float a, float b) { return b > 0.f ? a / b : 0.f; };
    return {q(v.r, m.r), q(v.g, m.g), q(v.b, m.b)};
}

/// The camera samples of one pixel and parity whose x_1 lie within the first one's filter
/// kernel on the same side of the same surface, merged as they are made: the filter treats
/// them as one neighbour (their sums add) standing at the first sample's place, and gives
/// each of them the same share per unit of modulation, so one record holds them all. At 4
/// samples per pixel that is about two records per pixel whatever the samples per phase:
/// the filter's memory is that of an image layer. 92 bytes.
///
/// The kernel is the pixel footprint's shape on the surface, scaled: an ellipse with the
/// filter radius across the view and radius / cos(theta) along the view's direction on the
/// surface (theta: the view's incidence, cos theta >= 1/16), so that it holds about as many
/// samples at every incidence as in a frontal view. A disc held almost none where a surface
/// is seen at a grazing angle (the HUD scene's road: 102 000 records for 112 000 samples);
/// with the ellipse cpim reaches 5 % there in ~75 phases instead of ~125. Its price is blur
/// along the view: at fixed radii (alpha = 1, 20 s) the 4 x 4 block means of the Cornell box
/// stray further from the reference (99th percentile 5.5 % against 2.9 % with a disc), but
/// with the radii shrinking as by default the error against the reference was lower at every
/// time from 0.5 to 20 s on the Cornell box and the same on the glass sphere (BENCHMARKS.md).
struct FilterGroup {
    Vec3 p;             ///< the first sample's x_1
    Vec3 n;             ///< its geometric normal, on the camera's side
    float radius;       ///< its filter radius (across the view)
    uint32_t woOct;     ///< its direction toward the camera (octahedral): the kernel's stretch
    uint32_t pixel;     ///< pixel index
    Rgb modulation;     ///< sum over the samples of camera throughput to x_1 times the albedo
    Rgb camera;         ///< sum of their after-bounce light found by the camera side alone,
                        ///< each divided by its own modulation
    Rgb light[2];       ///< the same for the light from light-path half 0 and half 1
    uint16_t valid[3];  ///< samples with a positive modulation in r, g and b
    uint16_t count;     ///< samples
};
static_assert(sizeof(FilterGroup) == 92, "filter group is 92 bytes");

/// The filter's records, one list per sample parity, each in pixel order.
class FilterGroups {
  public:
    /// The group that a camera sample of `pixel` with first vertex p (normal n on the
    /// camera's side, direction wo toward the camera, filter radius r) joins: a group of the
    /// same pixel and parity within whose first sample's kernel it lies, else a new one.
    /// Samples must come in pixel order. Returns the group's index in list(parity); the
    /// sample's values come later, by add().
    uint32_t place(uint32_t pixel, int parity, Vec3 p, Vec3 n, Vec3 wo, float r);
    /// Adds a sample to group g of `parity`: its modulation (camera throughput x albedo at
    /// x_1) and what its path found after the bounce, split as PhaseImage::quarters needs
    /// it (found by the camera side alone, from light-path half 0 and from half 1); the
    /// parts are divided here by the modulation, channel by channel.
    void add(int parity, uint32_t g, const Rgb& modulation, const Rgb& camera, const Rgb light[2]);
    /// Light from light-path halves 0 and 1 found for group g after the camera pass (the
    /// continuation's), already divided by the modulation.
    void addLight(int parity, uint32_t g, const Rgb light[2]);

    const std::vector<FilterGroup>& list(int parity) const { return m_groups[parity]; }
    size_t groups() const { return m_groups[0].size() + m_groups[1].size(); }
    uint64_t samples() const { return m_samples; }
    size_t bytes() const { return groups() * sizeof(FilterGroup); }

    /// Appends the groups of `o` (its pixels must follow this one's).
    void append(const FilterGroups& o);
    void clear();
    /// Removes the groups created after list sizes n0 and n1 (a dropped sample's).
    void truncate(size_t n0, size_t n1);

  private:
    std::vector<FilterGroup> m_groups[2];
    uint64_t m_samples = 0;
    uint32_t m_pixel = UINT32_MAX;  // the pixel now being placed, and its first groups
    size_t m_pixelBegin[2] = {0, 0};
};

struct FilterCounts {
    uint64_t candidates = 0;  ///< neighbour tests made
    size_t bytes = 0;         ///< memory the filter held beyond the groups
};

/// Filters the groups and adds their samples to the phase image (out.pixels, mean per pixel:
/// each sample weighs invSpp) and to the quarters; when out.bias is sized, the blur's bias
/// too (halfRadiusBias: the same filter over the kernel's inner half). No radius is larger than
/// `footprints` pixel footprints. Deterministic whatever the thread count.
FilterCounts filterFirstVertices(const FilterGroups& groups, float footprints, float invSpp,
                                 PhaseImage& out, QuarterSplit& quarters);

}  // namespace imphoton
