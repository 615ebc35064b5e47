#pragma once
// Pieces shared by the photon methods (pm and cpim): emitting light paths, the progressive
// radius schedule, and the density estimate at a camera vertex.
#include <atomic>
#include <optional>

#include "imphoton/core/rng.h"
#include "imphoton/integrators/integrator.h"
#include "imphoton/integrators/polarized_chain.h"
#include "imphoton/integrators/window_chain.h"
#include "imphoton/maps/photon_map.h"
#include "imphoton/materials/material.h"

namespace imphoton {

/// Random streams of light paths are kept apart from camera paths' by this index offset.
inline constexpr uint64_t kLightStreamOffset = uint64_t{1} << 62;
/// ... and cpim's aimed caustic paths (see CausticAim) from both by this one.
inline constexpr uint64_t kCausticStreamOffset = uint64_t{3} << 61;
/// ... and cpim's light paths aimed at the imphotons (cpim/light_guide.h) by this one.
inline constexpr uint64_t kGuideStreamOffset = uint64_t{5} << 60;

/// s_k with s_k² = prod_{i=1..k} (i + alpha) / (i + 1): the radius scale of phase k (0-based).
float progressiveRadiusScale(uint32_t phase, float alpha);

/// The photon methods' radii (gather discs, imphoton spheres, cpim's filter): factor x pixel
/// angle x unfolded path length from the camera x the progressive scale of the phase, kept
/// within a millionth and a tenth of the scene's radius.
struct RadiusRule {
    float pixelAngle, scale, rMin, rMax;
    static RadiusRule of(const Scene& scene, const PhaseContext& ctx);
    float at(float factor, float pathLength) const {
        return std::clamp(factor * pixelAngle * pathLength * scale, rMin, rMax);
    }
};

/// A light path leaving a light: the ray (origin already offset off an emitting surface)
/// and its flux weight beta (lm, light selection divided out).
struct EmittedPath {
    Ray ray;
    Rgb beta;
    bool atInfinity = false;            ///< from a light at infinity (sun, sky)
    const Material* emitter = nullptr;  ///< an area light's material (its polarization)
};
/// Lights at infinity send their paths from a disc facing them that covers the sphere
/// (center, radius): by default the scene's.
/// With skipInfinite, a light at infinity, once chosen, gives no path (its emission, a costly
/// sample of the sky's distribution, is not drawn).
std::optional<EmittedPath> emitLightPath(const Scene& scene, Pcg32& rng, bool skipInfinite = false);
std::optional<EmittedPath> emitLightPath(const Scene& scene, Pcg32& rng, Vec3 center, float radius,
                                         bool skipInfinite = false);

/// Where cpim's caustic photons of lights at infinity come from. Every L S+ D path from such a
/// light enters the bounding sphere of the delta surfaces first, so when that sphere is much
/// smaller than the scene's (the HUD: a windshield and two mirrors in a 1.4 km scene, where a
/// scene-wide disc put one photon in four million on the windshield and none in the caustic
/// map) those photons come from a second stream of paths aimed at it: exact, and as many
/// caustic photons as the delta surfaces intercept. The first stream then stores caustic
/// photons of local lights only.
struct CausticAim {
    bool on = false;
    Vec3 center;
    float radius = 0;
    static CausticAim of(const Scene& scene) {
        CausticAim a;
        a.on = scene.deltaRadius() > 0.f && scene.deltaRadius() < 0.25f * scene.radius();
        a.center = scene.deltaCenter();
        a.radius = scene.deltaRadius();
        return a;
    }
};

/// Geometric normal of a hit turned toward direction w.
inline Vec3 normalToward(const SurfaceHit& h, Vec3 w) {
    return faceForward(h.ng, w);
}

/// The direction w, given at a surface point with normal `from`, carried to a nearby point
/// with normal `to` by the rotation that takes `from` to `to` (Rodrigues). Density estimates
/// on curved surfaces use it: a photon arriving at grazing incidence on its own surface must
/// not fall below the horizon of the gather point merely because the normals differ by the
/// curvature across the radius — that would lose about (r / R)² of the light.
inline Vec3 carryDirection(Vec3 w, Vec3 from, Vec3 to) {
    const Vec3 v = cross(from, to);
    const float c = dot(from, to);
    if (c <= -0.999f) return w;
    return w * c + cross(v, w) + v * (dot(v, w) / (1.f + c));
}

/// A photon record for a light-path hit: flux beta arriving from direction -d.
inline Photon makePhoton(const SurfaceHit& h, Vec3 d, Rgb beta) {
    return Photon{beta, encodeOct(-d), encodeOct(normalToward(h, -d))};
}

/// What density estimates did: candidates tested (a cost) and photons that contributed.
struct GatherCounts {
    uint64_t candidates = 0, accepted = 0;
};

/// The bias of a density estimate made with a kernel of radius r, from the same estimate
/// made with radius r / 2 on the same query (the kernel's inner half, weighted 4x). A bias
/// growing as r^k leaves E(r) - E(r/2) = (1 - 2^-k) of it. Where the kernel crosses an edge or
/// a corner (the surface or its light ends inside it) k = 1 — the disc misses the part beyond
/// the edge — and b = 2 (E(r) - E(r/2)) is that bias averaged over the band along the edge;
/// where the light varies smoothly k = 2 (its curvature across the kernel) and b is 1.5x the
/// bias: an error bar on the safe side. Edges and corners are where photon maps' bias is
/// largest, so the factor is theirs (measured on a box corner: tests/scenes/bias_test.cpp).
/// Signed: a positive b means the estimate is too high. Unbiased methods have none.
inline Rgb halfRadiusBias(const Rgb& full, const Rgb& half) {
    return (full - half) * 2.f;
}

/// Jensen's radiance estimate at camera vertex `hit` (toward wo) from `map` within radius r:
/// sum of f(wo, w_p) Phi_p / (pi r² N_L) over photons that pass the surface tests (same side
/// of the surface as wo, normals within ~25°). Not multiplied by the camera throughput. In
/// two parts, for the variance split: byPart[0] from the photons with index below `split`,
/// byPart[1] from the others (their sum is the estimate). Adds to *counts. With `bias`, also
/// the estimate's bias (halfRadiusBias) from the same photons.
void gatherPhotonsSplit(const PhotonMap& map, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                        Vec3 wo, float r, double lightPaths, uint32_t split, Rgb byPart[2],
                        GatherCounts* counts, Rgb* bias = nullptr);

/// Stops a phase's light pass once its photon records outgrow the memory the maps may use
/// (PhaseContext::mapMemoryBytes), so that the phase is refused with the numbers instead of
/// exhausting the machine: the renderer's estimate before a phase assumes what the last phase
/// measured, or one record per light path in the first, and a scene may store many more.
class MapGrowthGuard {
  public:
    explicit MapGrowthGuard(double limitBytes) : m_limit(limitBytes) {}
    /// Whether more light paths may be traced (always, without a limit).
    bool open() const { return !(m_limit > 0) || static_cast<double>(m_bytes.load()) <= m_limit; }
    /// Counts the bytes a finished chunk of light paths left.
    void add(uint64_t bytes, uint64_t paths) {
        m_bytes += bytes;
        m_paths += paths;
    }
    /// Throws InputError with the numbers when the limit was passed.
    void check(const char* method, uint32_t phase, uint64_t lightPaths) const;

  private:
    double m_limit;
    std::atomic<uint64_t> m_bytes{0}, m_paths{0};
};

/// Russian roulette for light paths (pbrt-v4 SPPM): survive with the ratio of the new to the
/// old throughput, capped at 1; returns false when the path ends.
inline bool photonRoulette(Rgb& beta, const Rgb& betaBefore, Pcg32& rng) {
    const float before = betaBefore.maxComponent();
    if (before <= 0.f) return false;
    const float q = std::min(1.f, beta.maxComponent() / before);
    if (q >= 1.f) return true;
    if (rng.uniform() >= q) return false;
    beta *= 1.f / q;
    return true;
}

/// One scattering event of a light path at `hit` (arriving along d): samples the BSDF in
/// importance mode, updates the flux beta, plays Russian roulette, and returns the next ray,
/// or nothing when the path ends. `window` follows the path's window chain
/// (window_chain.h).
std::optional<Ray> scatterLightPath(const Scene& scene, const SurfaceHit& hit,
                                    const SurfaceBsdf& bsdf, Vec3 d, Rgb& beta, Pcg32& rng,
                                    WindowChain* window = nullptr);

/// The window chain of a light path as it leaves its light: open for lights at infinity in
/// a scene with windows (their light through a pane is next-event estimation's).
inline WindowChain windowChainOf(const Scene& scene, const EmittedPath& path) {
    WindowChain w;
    if (path.atInfinity && scene.hasWindows()) w.start(path.ray.d);
    return w;
}

/// What a light-path walk does at a hit: scatter on, or end the path there.
enum class LightWalk { Scatter, Stop };

/// The light-path walk every photon method shares (pm's photons, cpim's forward rays and
/// their continuation): from `hit`, reached along d with flux beta, at every hit that does
/// not absorb `visit(hit, bsdf, d, beta, depth)` decides (depth 0 at `hit`), then the path
/// scatters (scatterLightPath: importance sampling, roulette) and the next hit is found, for
/// at most maxDepth scattering events. `window` follows the window chain when given; `rays`
/// counts the intersection queries.
/// In a polarized scene the walk carries the light's polarization along its delta chains
/// (polarized_chain.h), from `emitter`'s state (nullptr: unpolarized): the factor is folded
/// into beta at each non-delta hit, before `visit` sees it.
template <class Visit>
void walkLightPathFrom(const Scene& scene, SurfaceHit hit, Vec3 d, Rgb beta, Pcg32& rng,
                       int maxDepth, WindowChain* window, uint64_t* rays, Visit&& visit,
                       const Material* emitter = nullptr) {
    PolarizedLight polar;
    polar.start(scene, emitter, d);
    for (int depth = 0; depth < maxDepth; ++depth) {
        const Material& mat = scene.material(hit.materialId);
        const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
        if (isAbsorber(bsdf.bsdf)) return;
        if (polar.active && !bsdf.isDelta()) {
            beta *= static_cast<float>(polar.depolarize());
            if (beta.isBlack()) return;
        }
        if (visit(static_cast<const SurfaceHit&>(hit), bsdf, d, static_cast<const Rgb&>(beta),
                  depth) == LightWalk::Stop)
            return;
        const auto ray = scatterLightPath(scene, hit, bsdf, d, beta, rng, window);
        if (!ray) return;
        if (polar.active && bsdf.isDelta()) polar.deltaEvent(mat, hit.ng, d, ray->d);
        ++*rays;
        if (!scene.intersect(*ray, &hit)) return;
        d = ray->d;
    }
}

/// The same from an emitted path's first ray.
template <class Visit>
void walkLightPath(const Scene& scene, const EmittedPath& path, Pcg32& rng, int maxDepth,
                   WindowChain* window, uint64_t* rays, Visit&& visit) {
    SurfaceHit hit;
    ++*rays;
    if (!scene.intersect(path.ray, &hit)) return;
    walkLightPathFrom(scene, hit, path.ray.d, path.beta, rng, maxDepth, window, rays, visit,
                      path.emitter);
}

}  // namespace imphoton
