#include "imphoton/integrators/direct_lighting.h"

#include "imphoton/integrators/window_chain.h"

namespace imphoton {

PendingDirect prepareDirect(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf,
                            Vec3 wo, Pcg32& rng, TransportMode mode, bool misWithBsdf) {
    const float uSel = rng.uniform();
    const Vec2 u{rng.uniform(), rng.uniform()};
    PendingDirect pd;
    if (scene.lights().empty()) return pd;
    float pmf;
    const size_t li = scene.directLights().sample(hit.p, uSel, &pmf);
    if (pmf <= 0.f) return pd;
    const auto ls = sampleLight(scene.lights()[li], hit.p, receiverNormal(hit, wo), u);
    if (!ls || ls->pdf <= 0.f || ls->L.isBlack()) return pd;
    const auto [f, bsdfPdf] = bsdf.evaluate(wo, ls->wi, mode);
    if (f.isBlack()) return pd;
    const float cosI = std::fabs(dot(ls->wi, hit.ns));
    pd.any = true;
    pd.shadowRay = scene.shadowRay(hit, *ls);
    pd.throughWindows = scene.hasWindows() && isInfinite(scene.lights()[li]);
    if (ls->delta) {
        pd.contribution = f * ls->L * (cosI / pmf);
    } else {
        const float lightPdf = pmf * ls->pdf;
        const float w = misWithBsdf ? powerHeuristic(lightPdf, bsdfPdf) : 1.f;
        pd.contribution = f * ls->L * (cosI * w / lightPdf);
    }
    return pd;
}

Rgb estimateDirect(const Scene& scene, const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 wo,
                   Pcg32& rng, TransportMode mode, bool misWithBsdf, uint64_t* rays) {
    const PendingDirect pd = prepareDirect(scene, hit, bsdf, wo, rng, mode, misWithBsdf);
    if (!pd.any) return {};
    ++*rays;
    if (pd.shadowRay && scene.embree().occluded(*pd.shadowRay))
        return directWhenBlocked(scene, pd, rays);
    return pd.contribution;
}

Rgb directWhenBlocked(const Scene& scene, const PendingDirect& pd, uint64_t* rays) {
    if (!pd.throughWindows || !pd.shadowRay) return {};
    const Rgb T = windowTransmittance(scene, *pd.shadowRay, rays);
    return T.isBlack() ? Rgb() : pd.contribution * T;
}

Rgb emissionFound(const Scene& scene, const Ray& ray, const SurfaceHit* hit, bool misWeighted,
                  Vec3 prevP, Vec3 prevN, float bsdfPdf) {
    const auto& lights = scene.lights();
    if (!hit) {
        Rgb L;
        for (uint32_t li : scene.infiniteLights()) {
            const Rgb Le = infiniteLe(lights[li], ray.d);
            if (Le.isBlack()) continue;
            const float w =
                misWeighted ? bsdfMisWeight(bsdfPdf, scene.directLights().pmf(prevP, li) *
                                                         infinitePdfLi(lights[li], ray.d, prevN))
                            : 1.f;
            L += Le * w;
        }
        return L;
    }
    if (hit->lightId < 0) return {};
    const Rgb Le = scene.material(hit->materialId).emission(hit->uv, dot(hit->ng, -ray.d));
    if (Le.isBlack() || !misWeighted) return Le;
    const auto li = static_cast<size_t>(hit->lightId);
    const auto& area = std::get<AreaLight>(lights[li]);
    return Le * bsdfMisWeight(bsdfPdf, scene.directLights().pmf(prevP, li) *
                                           area.pdfLi(prevP, hit->p, hit->ng));
}

}  // namespace imphoton
