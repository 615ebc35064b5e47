#pragma once
// Guided light paths: cpim's light paths from lights at infinity aimed at the imphotons.
//
// Why: a light at infinity (sun, sky) sends its paths from a disc facing it that covers the
// whole scene (lights/infinite_emission.h). In an open scene — a road with a 2 km ground, a
// street canyon, a plaza — the imphotons the camera stored lie within a few tens of metres,
// so almost no light path lands where it could reach one: the HUD's imphotons got no hit in
// 76800 light paths (cpim.h, starved imphotons).
//
// What: after step 4 the phase's imphotons are grouped into at most kMaxSpheres spheres (the
// largest split at the middle of its longest axis, until there are kMaxSpheres), each
// widened by kMargin so that it also holds the surfaces that light its imphotons. A second stream
// of light paths, one per light path index like the first, picks sphere k with probability w_k (its
// share of the imphotons) and starts on the disc of radius r_k that faces the chosen direction,
// centred on the sphere's centre (the same light, direction and direction pdf as the first
// stream; only the disc differs). Both streams estimate the same integral over (direction,
// point on the disc), so they are combined by the balance heuristic (Veach 1997, ch. 9):
// with N_L paths in each and, on a line at distance rho_k from centre k,
//     p_main = [rho_0 < R] / (pi R²),   q = sum_k w_k [rho_k < r_k] / (pi r_k²),
// every path of either stream carries Le / (pdf_dir pmf_light (p_main + q)): the first
// stream's states are multiplied by p_main / (p_main + q), the second's emitted with that
// weight. Exact for any spheres (overlapping, sticking out of the scene) and any weights,
// so the imphoton estimate stays unbiased; the spheres come from this phase's own camera
// paths, drawn before either stream's continuation, so each phase stays an independent
// estimate and the result does not depend on threads or ranks. Only the imphoton row uses
// the second stream: caustic photons and direct light are unchanged.
//
// When: only on request (render.guide_light_paths true); auto leaves it off. It does what it
// is for — on the sunlit ground before a wall 15 % of the light paths reach an imphoton
// instead of none, in a street canyon 4-5 %, and the imphotons no longer starve — but in
// every open scene measured the image then converges more slowly than when cpim lets its
// camera paths go on past the starved imphotons (BENCHMARKS.md, 2026-12-22): there the
// imphoton row is light that has bounced twice before the imphoton, a small and noisy part
// that next-event estimation toward the sun and sky at the continued camera vertices finds
// more cheaply. On the HUD it reaches 0.04 % of the light paths, and the imphotons stay
// starved either way.
#include <cstdint>
#include <optional>
#include <vector>

#include "imphoton/core/rng.h"
#include "imphoton/integrators/integrator.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/maps/imphoton_map.h"

namespace imphoton {

class ImphotonAim {
  public:
    static constexpr size_t kMaxSpheres = 64;
    /// A sphere's radius over its imphotons' bounding radius: room for the surfaces that
    /// light them (the ground before a façade, the dashboard under a windshield).
    static constexpr float kMargin = 1.5f;

    struct Sphere {
        Vec3 center;
        float radius = 0;
        float weight = 0;  ///< w_k: the share of the imphotons
    };

    /// The aim for this phase's imphotons: on with LightGuide::On in a scene with a light at
    /// infinity (auto leaves it off, see above).
    static ImphotonAim of(const Scene& scene, const ImphotonMap& imphotons, LightGuide mode);

    bool on() const { return !m_spheres.empty(); }
    const std::vector<Sphere>& spheres() const { return m_spheres; }
    /// sum_k w_k² R² / r_k²: how many times denser the aimed paths fall than the scene-wide
    /// ones, on average over the imphotons (each counted in its own sphere only).
    double densityGain() const { return m_densityGain; }

    /// The factor p_main / (p_main + q) of a first-stream path from a light at infinity that
    /// left along the line (o, d).
    float mainFactor(Vec3 o, Vec3 d) const;
    /// Second-stream path i: nothing when the light chosen is not at infinity.
    std::optional<EmittedPath> emit(const Scene& scene, Pcg32& rng) const;

  private:
    /// p_main + q on the line (o, d); `own` (the sphere the path was drawn in, or none) is
    /// counted without the test, which rounding could fail on its rim.
    double density(Vec3 o, Vec3 d, int own) const;
    std::vector<Sphere> m_spheres;  ///< empty: the guide is off
    Distribution1D m_pick;
    Vec3 m_sceneCenter;
    float m_sceneRadius = 0;
    double m_densityGain = 0;
};

/// The spheres of `points` (centres and radii): at most maxSpheres, each its points' bounding
/// sphere times `margin`, weights = their shares of the points.
std::vector<ImphotonAim::Sphere> groupIntoSpheres(const std::vector<Vec3>& centers,
                                                  const std::vector<float>& radii,
                                                  size_t maxSpheres, float margin);

}  // namespace imphoton
