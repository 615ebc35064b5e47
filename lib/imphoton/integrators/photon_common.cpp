#include "imphoton/integrators/photon_common.h"

#include <cstdio>

#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/geometry/offset.h"
#include "imphoton/lights/emission.h"

namespace imphoton {

float progressiveRadiusScale(uint32_t phase, float alpha) {
    double s2 = 1;
    for (uint32_t i = 1; i <= phase; ++i) s2 *= (i + double{alpha}) / (i + 1.0);
    return static_cast<float>(std::sqrt(s2));
}

RadiusRule RadiusRule::of(const Scene& scene, const PhaseContext& ctx) {
    const float pixelAngle = std::sqrt(scene.camera().pixelSolidAngle());
    const float scale = progressiveRadiusScale(ctx.phase, ctx.photon.alpha);
    return {pixelAngle, scale, 1e-6f * scene.radius(), 0.1f * scene.radius()};
}

std::optional<EmittedPath> emitLightPath(const Scene& scene, Pcg32& rng, bool skipInfinite) {
    return emitLightPath(scene, rng, scene.center(), scene.radius(), skipInfinite);
}

std::optional<EmittedPath> emitLightPath(const Scene& scene, Pcg32& rng, Vec3 center, float radius,
                                         bool skipInfinite) {
    const Distribution1D& sel = scene.lightSelection();
    if (sel.empty()) return std::nullopt;
    const size_t li = sel.sample(rng.uniform());
    const float pmf = sel.pmf(li);
    if (pmf <= 0.f) return std::nullopt;
    if (skipInfinite && isInfinite(scene.lights()[li])) return std::nullopt;
    const auto es = sampleEmission(scene.lights()[li], center, radius, rng);
    if (!es || es->weight.isBlack()) return std::nullopt;
    EmittedPath p;
    p.atInfinity = isInfinite(scene.lights()[li]);
    p.ray = es->ray;
    if (es->onSurface) p.ray.o = offsetRayOrigin(es->ray.o, es->errLight, es->nLight, es->ray.d);
    // Aimed at part of the scene: the path still crosses everything before it.
    if (p.atInfinity && radius < scene.radius())
        p.ray = startOutside(p.ray, scene.center(), scene.radius());
    p.beta = es->weight / pmf;
    if (const auto* area = std::get_if<AreaLight>(&scene.lights()[li]))
        p.emitter = &area->material();
    return p;
}

void gatherPhotonsSplit(const PhotonMap& map, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                        Vec3 wo, float r, double lightPaths, uint32_t split, Rgb byPart[2],
                        GatherCounts* counts, Rgb* bias) {
    byPart[0] = byPart[1] = Rgb();
    if (bias) *bias = Rgb();
    if (!(lightPaths > 0) || map.size() == 0) return;
    const Vec3 n = normalToward(hit, wo);
    const float innerR2 = 0.25f * r * r;
    Rgb sum[2], inner;
    counts->candidates += map.forEachWithin(hit.p, r, [&](uint32_t i, const Photon& ph, float d2) {
        const Vec3 np = decodeOct(ph.nOct);
        if (dot(np, n) < 0.9f) return;  // the other side of a thin wall, or another face
        const Vec3 wi = carryDirection(decodeOct(ph.wiOct), np, n);
        if (dot(wi, n) <= 0.f) return;
        const Rgb v = bsdf.f(wo, wi, TransportMode::Radiance) * ph.flux;
        sum[i >= split] += v;
        if (d2 < innerR2) inner += v;
        ++counts->accepted;
    });
    const float norm = static_cast<float>(1.0 / (double{kPi} * double{r} * double{r} * lightPaths));
    byPart[0] = sum[0] * norm;
    byPart[1] = sum[1] * norm;
    if (bias) *bias = halfRadiusBias(byPart[0] + byPart[1], inner * (4.f * norm));
}

void MapGrowthGuard::check(const char* method, uint32_t phase, uint64_t lightPaths) const {
    if (open()) return;
    const double bytes = static_cast<double>(m_bytes.load());
    const uint64_t paths = m_paths.load();
    char b[512];
    std::snprintf(b, sizeof b,
                  "%s: the photon records of phase %u passed %s, more than the %s the maps may "
                  "use, after %llu of its %llu light paths (%.0f bytes per light path); give "
                  "fewer light paths (render.light_paths_per_phase) or a smaller image",
                  method, phase + 1, formatGigabytes(bytes).c_str(),
                  formatGigabytes(m_limit).c_str(), static_cast<unsigned long long>(paths),
                  static_cast<unsigned long long>(lightPaths),
                  paths ? bytes / static_cast<double>(paths) : 0.0);
    throw InputError(b);
}

std::optional<Ray> scatterLightPath(const Scene& scene, const SurfaceHit& hit,
                                    const SurfaceBsdf& bsdf, Vec3 d, Rgb& beta, Pcg32& rng,
                                    WindowChain* window) {
    const float uc = rng.uniform();
    const Vec2 u{rng.uniform(), rng.uniform()};
    const auto bs = bsdf.sample(-d, uc, u, TransportMode::Importance);
    if (!bs || bs->pdf <= 0.f || bs->f.isBlack()) return std::nullopt;
    if (window) {
        if (bs->delta && bsdf.isDelta())
            window->deltaEvent(bs->transmission);
        else
            window->stop();
    }
    const Rgb before = beta;
    beta *= bs->f * (std::fabs(dot(bs->wi, hit.ns)) / bs->pdf);
    if (!photonRoulette(beta, before, rng)) return std::nullopt;
    return scene.spawnRay(hit, bs->wi);
}

}  // namespace imphoton
