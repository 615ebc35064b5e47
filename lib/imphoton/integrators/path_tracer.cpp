#include "imphoton/integrators/path_tracer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "imphoton/geometry/embree_scene.h"
#include "imphoton/integrators/direct_lighting.h"

namespace imphoton {

Rgb PathTracer::Li(const Scene& scene, Ray ray, Pcg32& rng, int maxDepth, uint64_t* rays,
                   bool* truncated) {
    Rgb L, beta(1.f);
    float etaScale = 1.f;
    bool specularBounce = true;  // the camera ray counts as "delta": no MIS on what it sees
    float prevBsdfPdf = 0.f;
    Vec3 prevP;
    const auto& lights = scene.lights();
    *truncated = false;

    for (int depth = 0;; ++depth) {
        SurfaceHit hit;
        ++*rays;
        if (!scene.intersect(ray, &hit)) {
            for (uint32_t li : scene.infiniteLights()) {
                const Rgb Le = infiniteLe(lights[li], ray.d);
                if (Le.isBlack()) continue;
                const float w =
                    specularBounce
                        ? 1.f
                        : bsdfMisWeight(prevBsdfPdf, scene.directLights().pmf(prevP, li) *
                                                         infinitePdfLi(lights[li], ray.d));
                L += beta * Le * w;
            }
            break;
        }
        const Material& mat = scene.material(hit.materialId);
        const Vec3 wo = -ray.d;

        // Emission seen by this ray.
        if (hit.lightId >= 0) {
            const Rgb Le = mat.emission(hit.uv, dot(hit.ng, wo));
            if (!Le.isBlack()) {
                float w = 1.f;
                if (!specularBounce) {
                    const auto& area = std::get<AreaLight>(lights[hit.lightId]);
                    w = bsdfMisWeight(prevBsdfPdf, scene.directLights().pmf(
                                                       prevP, static_cast<size_t>(hit.lightId)) *
                                                       area.pdfLi(prevP, hit.p, hit.ng));
                }
                L += beta * Le * w;
            }
        }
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
    const Camera& cam = scene.camera();
    const int w = cam.width(), h = cam.height();
    out.width = w;
    out.height = h;
    out.pixels.assign(static_cast<size_t>(w) * h, Rgb());
    struct RowStats {
        uint64_t rays = 0, dropped = 0, truncated = 0, paths = 0;
    };
    std::vector<RowStats> rows(h);
    std::atomic<bool> aborted{false};

    tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& r) {
        enableFlushToZero();
        for (int y = r.begin(); y != r.end(); ++y) {
            if (ctx.abort && ctx.abort->load(std::memory_order_relaxed)) {
                aborted = true;
                return;
            }
            RowStats& rs = rows[y];
            for (int x = 0; x < w; ++x) {
                const size_t pix = static_cast<size_t>(y) * w + x;
                Rgb sum;
                for (int s = 0; s < ctx.samplesPerPixel; ++s) {
                    Pcg32 rng = Pcg32::forPath(
                        ctx.seed, ctx.phase, pix * static_cast<uint64_t>(ctx.samplesPerPixel) + s);
                    const float jx = rng.uniform(), jy = rng.uniform();
                    const auto ray =
                        cam.generateRay(static_cast<float>(x) + jx, static_cast<float>(y) + jy);
                    ++rs.paths;
                    if (!ray) continue;
                    bool truncated;
                    const Rgb L = Li(scene, *ray, rng, ctx.maxDepth, &rs.rays, &truncated);
                    rs.truncated += truncated;
                    // No NaN, Inf or negative value may reach the film; count what is dropped.
                    if (!L.isFinite() || L.r < 0.f || L.g < 0.f || L.b < 0.f) {
                        ++rs.dropped;
                        continue;
                    }
                    sum += L;
                }
                out.pixels[pix] = sum / static_cast<float>(ctx.samplesPerPixel);
            }
        }
    });

    PhaseStats st;
    for (const RowStats& rs : rows) {
        st.paths += rs.paths;
        st.rays += rs.rays;
        st.droppedSamples += rs.dropped;
        st.truncatedPaths += rs.truncated;
    }
    st.aborted = aborted;
    return st;
}

}  // namespace imphoton
