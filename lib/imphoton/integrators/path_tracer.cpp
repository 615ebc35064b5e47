#include "imphoton/integrators/path_tracer.h"

#include "imphoton/integrators/camera_pass.h"
#include "imphoton/integrators/direct_lighting.h"

namespace imphoton {

Rgb PathTracer::Li(const Scene& scene, Ray ray, const SurfaceHit* firstHit, Pcg32& rng,
                   int maxDepth, uint64_t* rays, bool* truncated) {
    Rgb L, beta(1.f);
    float etaScale = 1.f;
    bool specularBounce = true;  // the camera ray counts as "delta": no MIS on what it sees
    float prevBsdfPdf = 0.f;
    Vec3 prevP;
    *truncated = false;

    for (int depth = 0;; ++depth) {
        SurfaceHit hit;
        ++*rays;
        if (!cameraPathVertex(scene, ray, depth, firstHit, &hit)) {
            L += beta * emissionFound(scene, ray, nullptr, !specularBounce, prevP, prevBsdfPdf);
            break;
        }
        const Material& mat = scene.material(hit.materialId);
        const Vec3 wo = -ray.d;

        // Emission seen by this ray.
        if (hit.lightId >= 0)
            L += beta * emissionFound(scene, ray, &hit, !specularBounce, prevP, prevBsdfPdf);
        if (depth + 1 >= maxDepth) {
            *truncated = true;
            break;
        }

        const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
        if (isAbsorber(bsdf.bsdf)) break;
        const bool delta = bsdf.isDelta();
        if (!delta)
            L += beta *
                 estimateDirect(scene, hit, bsdf, wo, rng, TransportMode::Radiance, true, rays);

        const float uc = rng.uniform();
        const Vec2 u{rng.uniform(), rng.uniform()};
        const auto bs = bsdf.sample(wo, uc, u, TransportMode::Radiance);
        if (!bs || bs->pdf <= 0.f || bs->f.isBlack()) break;
        beta *= bs->f * (std::fabs(dot(bs->wi, hit.ns)) / bs->pdf);
        if (bs->transmission) etaScale *= bs->etaRel * bs->etaRel;
        specularBounce = bs->delta;
        prevBsdfPdf = bs->pdf;
        prevP = hit.p;
        ray = scene.spawnRay(hit, bs->wi);

        if (depth >= 2) {
            const float m = beta.maxComponent() * etaScale;
            if (m < 1.f) {
                const float q = std::max(0.f, m);
                if (rng.uniform() >= q) break;
                beta *= 1.f / q;
            }
        }
        if (beta.isBlack()) break;
    }
    return L;
}

PhaseStats PathTracer::runPhase(const Scene& scene, const PhaseContext& ctx, PhaseImage& out) {
    struct Row : CameraRow {
        uint64_t truncated = 0;
    };
    std::vector<Row> rows;
    const bool done = runCameraPass(
        scene, ctx, out, rows,
        [&](const Ray& ray, const SurfaceHit* firstHit, Pcg32& rng, Row& row, size_t, int) {
            bool truncated;
            const Rgb L = Li(scene, ray, firstHit, rng, ctx.maxDepth, &row.rays, &truncated);
            row.truncated += truncated;
            return L;
        });
    PhaseStats st;
    for (const Row& r : rows) {
        st.paths += r.paths;
        st.rays += r.rays;
        st.droppedSamples += r.dropped;
        st.truncatedPaths += r.truncated;
    }
    st.aborted = !done;
    return st;
}

}  // namespace imphoton
