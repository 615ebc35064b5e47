#include "imphoton/lights/area.h"

#include <algorithm>

#include "imphoton/core/frame.h"
#include "imphoton/core/sampling.h"

namespace imphoton {

namespace {
// The cone of directions from p that meet the sphere: 1 - cos(theta_max) and sin²(theta_max).
// Below sin² = 6.85e-4 (1.5°) 1 - cos is taken from its Taylor series, which float
// cancellation would otherwise lose (a 5 cm lamp 100 m away must not get pdf 0 or inf).
constexpr float kSmallConeSin2 = 6.8523e-4f;  // sin²(1.5°)
struct SphereCone {
    float sin2Max = 0, oneMinusCosMax = 0;
    bool outside = false;
};
SphereCone sphereCone(const Sphere& s, Vec3 p) {
    SphereCone c;
    const float d2 = lengthSquared(p - s.center);
    const float r2 = s.radius * s.radius;
    // Within a relative 1e-4 of the surface the cone degenerates; area sampling is exact there.
    if (!(d2 > r2 * 1.0002f)) return c;
    c.outside = true;
    c.sin2Max = r2 / d2;
    c.oneMinusCosMax = c.sin2Max < kSmallConeSin2 ? 0.5f * c.sin2Max * (1.f + 0.25f * c.sin2Max)
                                                  : 1.f - std::sqrt(1.f - c.sin2Max);
    return c;
}
}  // namespace

AreaLight::AreaLight(const TriangleMesh* mesh, const Material* material)
    : m_mesh(mesh), m_material(material) {
    std::vector<double> areas(mesh->triangles.size());
    double total = 0;
    Vec3d centroid;
    for (size_t i = 0; i < areas.size(); ++i) {
        const auto& t = mesh->triangles[i];
        const Vec3d a = vertexD(t[0]), b = vertexD(t[1]), c = vertexD(t[2]);
        areas[i] = 0.5 * length(cross(b - a, c - a));
        const Vec3 n = mesh->faceNormals.empty() ? toFloat(normalize(cross(b - a, c - a)))
                                                 : mesh->faceNormals[i];
        m_emitterTriangles.push_back({a, b, c, n});
        total += areas[i];
        centroid = centroid + (a + b + c) * (areas[i] / 3.0);
    }
    m_area = static_cast<float>(total);
    if (total > 0) m_centroid = toFloat(centroid * (1.0 / total));
    for (const EmitterTriangle& t : m_emitterTriangles)
        for (const Vec3d& p : {t.p0, t.p1, t.p2})
            m_boundingRadius =
                std::max(m_boundingRadius, static_cast<float>(length(p - toDouble(m_centroid))));
    m_triangles = Distribution1D(std::move(areas));
}

AreaLight::AreaLight(const Sphere* sphere, const Material* material)
    : m_sphere(sphere), m_material(material) {
    m_area = 4.f * kPi * sphere->radius * sphere->radius;
    m_centroid = sphere->center;
    m_boundingRadius = sphere->radius;
}

std::optional<AreaLight::SurfacePoint> AreaLight::samplePoint(Vec2 u) const {
    SurfacePoint sp;
    if (m_mesh) {
        float ur;
        const size_t ti = m_triangles.sample(u.x, &ur);
        const EmitterTriangle& tri = m_emitterTriangles[ti];
        const Vec2 b = sampleUniformTriangle({ur, u.y});
        const float b0 = 1.f - b.x - b.y;
        // In double, rounded once: the point lies on the exact triangle whose area the pdf
        // uses, within half a float step.
        sp.p = toFloat(tri.p0 * double{b0} + tri.p1 * double{b.x} + tri.p2 * double{b.y});
        sp.err = abs(sp.p) * gammaBound(2);
        sp.n = tri.n;
        if (m_material->texture && !m_mesh->uvs.empty()) {
            const auto& t = m_mesh->triangles[ti];
            const Vec2 t0 = m_mesh->uvs[t[0]], t1 = m_mesh->uvs[t[1]], t2 = m_mesh->uvs[t[2]];
            sp.uv = {t0.x * b0 + t1.x * b.x + t2.x * b.y, t0.y * b0 + t1.y * b.x + t2.y * b.y};
        }
    } else {
        sp.n = sampleUniformSphere(u);
        sp.p = m_sphere->center + sp.n * m_sphere->radius;
        sp.err = abs(sp.p) * gammaBound(5);
        if (m_material->texture)
            sp.uv = {std::atan2(sp.n.y, sp.n.x) / (2.f * kPi) + 0.5f, safeAcos(sp.n.z) / kPi};
    }
    return sp;
}

std::optional<LightSample> AreaLight::sampleLi(Vec3 p, Vec2 u) const {
    if (m_sphere) {
        // Seen from outside, a sphere is sampled over the cone it subtends (pbrt's method):
        // uniform in solid angle, every sample on the visible cap. Area sampling would put
        // half the samples on the far side, occluded by the lamp itself, and leave direct
        // light from a small round lamp with a relative deviation near 1 per sample.
        const SphereCone c = sphereCone(*m_sphere, p);
        if (c.outside) return sampleSphereCone(p, u, c.sin2Max, c.oneMinusCosMax);
    }
    const auto sp = samplePoint(u);
    if (!sp) return std::nullopt;
    const Vec3 d = sp->p - p;
    const float d2 = lengthSquared(d);
    if (d2 == 0.f) return std::nullopt;
    const float dist = std::sqrt(d2);
    const Vec3 wi = d / dist;
    const float cosL = dot(sp->n, -wi);
    if (cosL == 0.f) return std::nullopt;
    return makeSample(*sp, wi, dist, d2 / (std::fabs(cosL) * m_area));
}

std::optional<LightSample> AreaLight::sampleSphereCone(Vec3 p, Vec2 u, float sin2Max,
                                                       float oneMinusCosMax) const {
    // theta: angle at p from the axis toward the centre; alpha: angle at the centre from
    // the axis back toward p, to the sampled point.
    const float sin2Theta =
        sin2Max < kSmallConeSin2 ? sin2Max * u.x : 1.f - sqr(1.f - u.x * oneMinusCosMax);
    const float cosTheta = std::sqrt(std::max(0.f, 1.f - sin2Theta));
    const float sinMax = std::sqrt(sin2Max);
    const float cosAlpha = std::clamp(
        sin2Theta / sinMax + cosTheta * std::sqrt(std::max(0.f, 1.f - sin2Theta / sin2Max)), -1.f,
        1.f);
    const float sinAlpha = std::sqrt(std::max(0.f, 1.f - cosAlpha * cosAlpha));
    const float phi = 2.f * kPi * u.y;
    const Vec3 axis = normalize(m_sphere->center - p);
    const Frame f = Frame::fromNormal(axis);
    SurfacePoint sp;
    sp.n = -f.toWorld({sinAlpha * std::cos(phi), sinAlpha * std::sin(phi), cosAlpha});
    sp.p = m_sphere->center + sp.n * m_sphere->radius;
    sp.err = abs(sp.p) * gammaBound(5);
    if (m_material->texture)
        sp.uv = {std::atan2(sp.n.y, sp.n.x) / (2.f * kPi) + 0.5f, safeAcos(sp.n.z) / kPi};
    const Vec3 d = sp.p - p;
    const float dist = length(d);
    if (!(dist > 0.f)) return std::nullopt;
    return makeSample(sp, d / dist, dist, uniformConePdf(oneMinusCosMax));
}

std::optional<LightSample> AreaLight::makeSample(const SurfacePoint& sp, Vec3 wi, float dist,
                                                 float pdf) const {
    const Rgb L = m_material->emission(sp.uv, dot(sp.n, -wi));
    if (L.isBlack() || !std::isfinite(pdf) || !(pdf > 0.f)) return std::nullopt;
    LightSample s;
    s.L = L;
    s.wi = wi;
    s.dist = dist;
    s.pdf = pdf;
    s.onSurface = true;
    s.pLight = sp.p;
    s.nLight = sp.n;
    s.errLight = sp.err;
    return s;
}

float AreaLight::pdfLi(Vec3 p, Vec3 pl, Vec3 nl) const {
    if (m_sphere) {
        // Any point a ray from p reaches first lies in the cone sampleLi draws from.
        const SphereCone c = sphereCone(*m_sphere, p);
        if (c.outside) return uniformConePdf(c.oneMinusCosMax);
    }
    const Vec3 d = pl - p;
    const float d2 = lengthSquared(d);
    const float c = std::fabs(dot(nl, d)) / std::sqrt(d2);
    if (c == 0.f) return 0.f;
    return d2 / (c * m_area);
}

std::optional<EmissionSample> AreaLight::sampleLe(Vec2 u1, Vec2 u2, Pcg32& rng, Vec3, float) const {
    const auto pt = samplePoint(u1);
    if (!pt) return std::nullopt;
    const bool twoSided = m_material->twoSided;
    Vec3 n = pt->n;
    float sides = 1.f;
    if (twoSided) {
        sides = 2.f;
        if (rng.uniform() < 0.5f) n = -n;
    }
    const Frame f = Frame::fromNormal(n);
    const Vec3 dl = sampleCosineHemisphere(u2);
    if (dl.z <= 0.f) return std::nullopt;
    const Rgb Le = m_material->emission(pt->uv, twoSided ? 1.f : dl.z);
    EmissionSample es;
    es.ray.d = normalize(f.toWorld(dl));
    es.ray.o = pt->p;
    // Le cos / (pdfPos * pdfDir) = Le cos / ((1/A) * (cos/pi) * (1/sides)).
    es.weight = Le * (kPi * m_area * sides);
    es.nLight = n;
    es.errLight = pt->err;
    es.onSurface = true;
    return es;
}

float AreaLight::power(float) const {
    const float sides = m_material->twoSided ? 2.f : 1.f;
    return kPi * m_area * m_material->meanEmission().luminance() * sides;
}

}  // namespace imphoton
