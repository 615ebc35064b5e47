#include "imphoton/integrators/window_chain.h"

#include "imphoton/integrators/polarized_chain.h"
#include "imphoton/materials/material.h"

namespace imphoton {

Rgb windowTransmittance(const Scene& scene, Ray ray, uint64_t* rays, Vec3* exit,
                        SurfaceHit* stoppedAt) {
    const Vec3 w = ray.d;
    Rgb T(1.f);
    // In a polarized scene the panes' s/p transmittances act in sequence on light that the
    // surface at the ray's origin depolarizes and that comes unpolarized from infinity.
    PolarizedChain polar;
    polar.startAtSurface(scene, ray.d);
    for (int faces = 0;; ++faces) {
        SurfaceHit hit;
        ++*rays;
        if (!scene.intersect(ray, &hit)) {
            if (exit) *exit = ray.d;
            if (polar.active) T *= static_cast<float>(polar.depolarize());
            return sameDirection(ray.d, w) ? T : Rgb();
        }
        if (faces == kMaxWindowFaces) return {};
        const Material& mat = scene.material(hit.materialId);
        if (!mat.isWindow()) {
            if (stoppedAt) *stoppedAt = hit;
            return {};
        }
        const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
        const auto t = bsdf.deltaTransmit(-ray.d, TransportMode::Radiance);
        if (!t) return {};
        T *= t->weight;
        if (polar.active) polar.deltaEvent(mat, hit.ng, ray.d, t->wi);
        ray = scene.spawnRay(hit, t->wi);
    }
}

}  // namespace imphoton
