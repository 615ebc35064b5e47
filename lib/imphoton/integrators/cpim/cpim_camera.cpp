#include "imphoton/integrators/cpim/cpim_camera.h"

#include <limits>

#include "imphoton/integrators/direct_lighting.h"

namespace imphoton {

bool storeImphotonHere(const Material& m, int diffuseIndex, int mergeDepth, Vec3 p, float r,
                       const std::vector<LightBound>& lights) {
    if (diffuseIndex < mergeDepth) return false;
    if (diffuseIndex >= mergeDepth + 2) return true;
    if (m.isNearSpecular()) return false;
    const float near = kNearLightRadii * r;
    for (const LightBound& l : lights)
        if (length(p - l.center) - l.radius < near) return false;
    return true;
}

std::vector<LightBound> nearLightBounds(const Scene& scene) {
    std::vector<LightBound> out;
    for (const Light& l : scene.lights())
        if (const auto b = lightBounds(l)) out.push_back(*b);
    if (out.size() > kMaxNearLights) out.clear();
    return out;
}

void CpimCameraPath::trace(const Ray& cameraRay, const SurfaceHit* firstHit) {
    walkCameraPath(m_set.scene, cameraRay, firstHit, m_rng, m_set.maxDepth, &m_row.rays, *this);
}

// Emission the path finds: full weight through the camera's delta chain, MIS weight right
// after a non-delta vertex, and nothing after delta events that follow a non-delta vertex
// (the caustic map's share) — but for a window chain to a light at infinity, next-event
// estimation's (window_chain.h).
void CpimCameraPath::escaped(const Ray& ray, const CameraPathState& st, int nonDelta) {
    const Scene& scene = m_set.scene;
    if (nonDelta == 0)
        *m_cameraOut += st.beta * infiniteSeenByCamera(scene, ray.d, st.view.unbentTo(ray.d));
    else if (!st.lastDelta || st.window.unbentTo(ray.d))
        *m_cameraOut +=
            st.beta * emissionFound(scene, ray, nullptr, true, st.prevP, st.prevN, st.prevPdf);
}

void CpimCameraPath::emitter(const Ray& ray, const SurfaceHit& hit, const Material&,
                             const CameraPathState& st, int nonDelta, float polarized) {
    if (nonDelta == 0 || !st.lastDelta)
        *m_cameraOut += st.beta * (emissionFound(m_set.scene, ray, &hit, nonDelta > 0, st.prevP,
                                                 st.prevN, st.prevPdf) *
                                   polarized);
}

Walk CpimCameraPath::nonDeltaVertex(const CameraVertex& v, const CameraPathState& st, Pcg32& rng) {
    const Scene& scene = m_set.scene;
    const Rgb& beta = st.beta;
    if (m_set.caustics.size()) {
        Rgb parts[2], b;
        gatherPhotonsSplit(m_set.caustics, v.hit, v.bsdf, v.wo,
                           m_set.radii.at(m_set.causticFactor, v.pathLength), m_set.lightPaths,
                           m_set.causticSplit, parts, &m_row.gathers, &b);
        m_lightOut[0] += beta * parts[0];
        m_lightOut[1] += beta * parts[1];
        bias += beta * b;
    }
    const float rImphoton = m_set.radii.at(m_set.imphotonFactor, v.pathLength);
    // The merge vertex; in a probe phase (continuing, yet storing) the imphoton is only
    // counted and the path goes on.
    const bool merge = !m_set.continuePastMerge || (m_set.storeImphotons && !m_probed);
    if (merge && storeImphotonHere(v.material, v.nonDelta, m_set.mergeDepth, v.hit.p, rImphoton,
                                   m_set.lights)) {
        storeImphoton(v.hit, v.wo, beta, rImphoton);
        if (!m_set.continuePastMerge) {
            *m_cameraOut += beta * estimateDirect(scene, v.hit, v.bsdf, v.wo, rng,
                                                  TransportMode::Radiance, false, &m_row.rays);
            return Walk::Stop;
        }
        m_probed = true;
    }
    *m_cameraOut += beta * estimateDirect(scene, v.hit, v.bsdf, v.wo, rng, TransportMode::Radiance,
                                          true, &m_row.rays);
    // Only a Lambertian x_1 is filtered: there the light after the bounce, over the albedo,
    // does not depend on the direction the camera looks from.
    if (v.nonDelta == 1 && m_set.filterFactor > 0.f)
        if (const auto* d = std::get_if<DiffuseBsdf>(&v.bsdf.bsdf))
            startFilter(v.hit, v.wo, beta, d->rho, v.pathLength);
    return Walk::Continue;
}

void CpimCameraPath::commitFilter() {
    m_row.filter.add(m_pixelTag.parity(), m_group, m_modulation, m_afterCamera, m_afterLight);
}

void CpimCameraPath::startFilter(const SurfaceHit& hit, Vec3 wo, Rgb beta, const Rgb& albedo,
                                 float pathLength) {
    m_group =
        m_row.filter.place(m_pixelTag.index(), m_pixelTag.parity(), hit.p, normalToward(hit, wo),
                           wo, m_set.radii.at(m_set.filterFactor, pathLength));
    m_modulation = beta * albedo;
    m_cameraOut = &m_afterCamera;
    m_lightOut = m_afterLight;
}

void CpimCameraPath::storeImphoton(const SurfaceHit& hit, Vec3 wo, Rgb beta, float r) {
    if (!m_set.storeImphotons) return;
    Imphoton rec;
    // Behind a filtered x_1 the weight is demodulated (divided by x_1's throughput x albedo,
    // channel by channel), as the filter group's sums are.
    rec.pixel = (filtered() ? SampleTag::group(m_group, m_pixelTag.parity()) : m_pixelTag).bits();
    rec.weight = (filtered() ? demodulate(beta, m_modulation) : beta) * (1.f / (kPi * r * r));
    rec.ngOct = encodeOct(normalToward(hit, wo));
    rec.nsOct = encodeOct(hit.ns);
    rec.woOct = encodeOct(wo);
    rec.material = hit.materialId;
    rec.uv16 = packUv(hit.uv);
    if (!rec.weight.isFinite()) return;
    m_row.spheres.push_back({hit.p, r});
    m_row.records.push_back(rec);
}

bool traceCameraPaths(const Scene& scene, const PhaseContext& ctx, const CpimCameraSettings& cs,
                      QuarterSplit& quarters, PhaseImage& out, std::vector<CpimRow>& rows) {
    const float invSpp = 1.f / static_cast<float>(ctx.samplesPerPixel);
    return runCameraPass(
        scene, ctx, out, rows,
        [&](const Ray& cameraRay, const SurfaceHit* firstHit, Pcg32& rng, CpimRow& row,
            size_t pixel, int sample) {
            row.setMarks();
            const SampleTag tag = SampleTag::pixel(static_cast<uint32_t>(pixel), sample & 1);
            CpimCameraPath path(cs, rng, row, tag);
            path.trace(cameraRay, firstHit);
            if (path.filtered()) {
                // Dropped (NaN, Inf or negative) before it reaches its group.
                const Rgb before = path.camera + path.light[0] + path.light[1];
                if (!isValidSample(path.afterBounce()) || !isValidSample(before))
                    return Rgb(std::numeric_limits<float>::quiet_NaN());
                path.commitFilter();
            }
            const Rgb v = quarters.addSample(pixel, sample, path.camera, path.light);
            if (!out.bias.empty() && isValidSample(v) && path.bias.isFinite())
                out.bias[pixel] += path.bias.luminance() * invSpp;
            return v;
        });
}

}  // namespace imphoton
