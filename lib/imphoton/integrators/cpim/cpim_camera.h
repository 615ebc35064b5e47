#pragma once
// cpim's step 3: one camera sample's backward path — direct light by MIS, caustic gathering
// at every non-delta vertex, the imphoton at the merge vertex x_k, and (with filtering) the
// first vertex x_1 handed to the path-space filter with what the path found after it.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "imphoton/core/rng.h"
#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/camera_walk.h"
#include "imphoton/integrators/cpim/first_vertex_filter.h"
#include "imphoton/integrators/cpim/sample_tag.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/maps/imphoton_map.h"
#include "imphoton/maps/photon_map.h"

namespace imphoton {

/// What the camera samples of one image row leave behind.
struct CpimRow : CameraRow {
    GatherCounts gathers;
    std::vector<std::pair<Vec3, float>> spheres;
    std::vector<Imphoton> records;  // pixel: a pixel, or a filter group of this row
    FilterGroups filter;
    size_t mark = 0, filterMark[2] = {0, 0};
    /// Before each sample: what rollback() returns to.
    void setMarks() {
        mark = records.size();
        filterMark[0] = filter.list(0).size();
        filterMark[1] = filter.list(1).size();
    }
    /// A dropped sample must not leave an imphoton or a filter group behind.
    void rollback() {
        records.resize(mark);
        spheres.resize(mark);
        filter.truncate(filterMark[0], filterMark[1]);
    }
};

/// The scene's finite lights for the depth rule; empty when there are more than
/// kMaxNearLights (the rule then looks at the BSDF alone, so that a scene of a thousand
/// lamps does not pay a thousand distance tests per camera path).
std::vector<LightBound> nearLightBounds(const Scene& scene);
inline constexpr size_t kMaxNearLights = 64;

/// A density estimate of radius r at distance d from a small source is biased by about
/// 0.75 (r / d)² (the curvature of the 1 / d² falloff across the sphere): more than 1 %
/// within ten radii.
inline constexpr float kNearLightRadii = 10.f;

/// The depth rule, the paper's "from local illumination conditions (distance to the light
/// source, the shape of the surface BDF)": whether the camera path stores its imphoton at
/// its non-delta vertex number `diffuseIndex` (at p, imphoton radius r). From mergeDepth on,
/// the imphoton goes one bounce further, at most twice, where its density estimate would be
/// poor: on a near-specular glossy vertex (noisy: the BSDF is a spike) and within
/// kNearLightRadii radii of a light (biased). Both are functions of the vertex alone, so the
/// partition of cpim.h stays exact.
bool storeImphotonHere(const Material& m, int diffuseIndex, int mergeDepth, Vec3 p, float r,
                       const std::vector<LightBound>& lights);

struct CpimCameraSettings {
    const Scene& scene;
    const PhotonMap& caustics;
    uint32_t causticSplit;  ///< caustic photons below this index are from light-path half 0
    double lightPaths;
    RadiusRule radii;
    float causticFactor, imphotonFactor;
    float filterFactor;  ///< 0: no filtering
    int maxDepth, mergeDepth;
    bool storeImphotons;
    bool continuePastMerge;  ///< starved imphotons (cpim/cpim.h): the path goes on past the merge
                             ///< vertex (with storeImphotons, a probe: stored, counted only)
    const std::vector<LightBound>& lights;  ///< for the depth rule
};

/// Traces one camera sample. camera/light: its value before the filtered vertex (all of it
/// when nothing is filtered), as QuarterSplit::addSample wants it. When filtered() is true
/// the part after x_1 is held back: afterBounce() is its total, and commitFilter() adds it
/// to the sample's filter group (once the sample is known to be valid).
class CpimCameraPath {
  public:
    CpimCameraPath(const CpimCameraSettings& s, Pcg32& rng, CpimRow& row, SampleTag pixelTag)
        : m_set(s), m_rng(rng), m_row(row), m_pixelTag(pixelTag) {}

    void trace(const Ray& cameraRay, const SurfaceHit* firstHit);

    Rgb camera, light[2];
    Rgb bias;  ///< the caustic estimates' bias (halfRadiusBias), times the camera throughput
    bool filtered() const { return m_group != kNoGroup; }
    Rgb afterBounce() const { return m_afterCamera + m_afterLight[0] + m_afterLight[1]; }
    void commitFilter();

    // The walk's hooks (camera_walk.h).
    static constexpr bool kStopsAtLastVertex = false;
    void escaped(const Ray& ray, const CameraPathState& st, int nonDelta);
    void emitter(const Ray& ray, const SurfaceHit& hit, const Material& m,
                 const CameraPathState& st, int nonDelta, float polarized);
    Walk nonDeltaVertex(const CameraVertex& v, const CameraPathState& st, Pcg32& rng);

  private:
    void storeImphoton(const SurfaceHit& hit, Vec3 wo, Rgb beta, float r);
    void startFilter(const SurfaceHit& hit, Vec3 wo, Rgb beta, const Rgb& albedo, float pathLength);

    const CpimCameraSettings& m_set;
    Pcg32& m_rng;
    CpimRow& m_row;
    SampleTag m_pixelTag;  // the sample's pixel and parity
    static constexpr uint32_t kNoGroup = UINT32_MAX;
    uint32_t m_group = kNoGroup;  // the filter group of x_1, in the list of the sample's parity
    Rgb m_modulation;             // camera throughput to x_1 times the albedo there
    // Where contributions go: camera/light until x_1 is filtered, then the after-bounce sums
    // that end up in the filter group.
    Rgb m_afterCamera, m_afterLight[2];
    Rgb* m_cameraOut = &camera;
    Rgb* m_lightOut = light;
    bool m_probed = false;  // a probe phase's imphoton was counted: the path went on past it
};

/// Step 3 over the image: every camera sample traced, its value (or NaN, to be dropped, when
/// its filtered part is invalid) into `quarters`, its caustic estimates' bias into out.bias
/// when that is sized, the rows' imphotons and filter groups left in `rows` for step 4. False
/// when the phase was aborted.
bool traceCameraPaths(const Scene& scene, const PhaseContext& ctx, const CpimCameraSettings& cs,
                      QuarterSplit& quarters, PhaseImage& out, std::vector<CpimRow>& rows);

}  // namespace imphoton
