#include "imphoton/lights/emission.h"

#include "imphoton/core/frame.h"
#include "imphoton/core/sampling.h"

namespace imphoton {

namespace {

// A ray arriving from direction toLight (unit, pointing at the light at infinity): starts on
// a disk of radius R centred on the scene, pushed out to the bounding sphere.
Ray rayFromInfinity(Vec3 toLight, Vec3 center, float radius, Vec2 u) {
    const Frame f = Frame::fromNormal(toLight);
    const Vec2 d = sampleConcentricDisk(u);
    Ray r;
    r.o = center + toLight * (1.01f * radius) + (f.s * d.x + f.t * d.y) * radius;
    r.d = -toLight;
    return r;
}

}  // namespace

std::optional<EmissionSample> sampleEmission(const Light& light, Vec3 center, float radius,
                                             Pcg32& rng) {
    const Vec2 u1{rng.uniform(), rng.uniform()}, u2{rng.uniform(), rng.uniform()};
    EmissionSample es;
    if (const auto* p = std::get_if<PointLight>(&light)) {
        es.ray = {p->position, sampleUniformSphere(u1), kInf};
        es.weight = p->intensity * (4.f * kPi);
        es.nLight = es.ray.d;
        return es;
    }
    if (const auto* s = std::get_if<SpotLight>(&light)) {
        const float omc = 1.f - s->cosOuter;
        const Frame f = Frame::fromNormal(s->axis);
        const Vec3 d = normalize(f.toWorld(sampleUniformCone(u1, omc)));
        const float fo = s->falloff(dot(d, s->axis));
        if (fo <= 0.f) return std::nullopt;
        es.ray = {s->position, d, kInf};
        es.weight = s->intensity * (fo / uniformConePdf(omc));
        es.nLight = d;
        return es;
    }
    if (const auto* a = std::get_if<AreaLight>(&light)) {
        const auto pt = a->samplePoint(u1);
        if (!pt) return std::nullopt;
        const bool twoSided = a->material().twoSided;
        Vec3 n = pt->n;
        float sides = 1.f;
        if (twoSided) {
            sides = 2.f;
            if (rng.uniform() < 0.5f) n = -n;
        }
        const Frame f = Frame::fromNormal(n);
        const Vec3 dl = sampleCosineHemisphere(u2);
        if (dl.z <= 0.f) return std::nullopt;
        const Rgb Le = a->material().emission(pt->uv, twoSided ? 1.f : dl.z);
        es.ray.d = normalize(f.toWorld(dl));
        es.ray.o = pt->p;
        // Le cos / (pdfPos * pdfDir) = Le cos / ((1/A) * (cos/pi) * (1/sides)).
        es.weight = Le * (kPi * a->area() * sides);
        es.nLight = n;
        es.errLight = pt->err;
        es.onSurface = true;
        return es;
    }
    Vec3 toLight;
    float pdfDir;
    Rgb Le;
    if (const auto* s = std::get_if<SunLight>(&light)) {
        toLight = normalize(s->frame.toWorld(sampleUniformCone(u1, s->oneMinusCosMax)));
        pdfDir = uniformConePdf(s->oneMinusCosMax);
        Le = s->radiance;
    } else {
        const auto ls = sampleLight(light, center, u1);
        if (!ls || ls->pdf <= 0.f) return std::nullopt;
        toLight = ls->wi;
        pdfDir = ls->pdf;
        Le = ls->L;
    }
    es.ray = rayFromInfinity(toLight, center, radius, u2);
    es.weight = Le * (kPi * radius * radius / pdfDir);
    es.nLight = -toLight;
    return es;
}

}  // namespace imphoton
