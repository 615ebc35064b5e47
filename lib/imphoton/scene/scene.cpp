#include "imphoton/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "imphoton/core/error.h"
#include "imphoton/geometry/offset.h"

namespace imphoton {

namespace {

Camera buildCamera(const CameraDesc& c, Vec3d origin) {
    checkCameraDesc(c);
    return Camera(c.type, toFloat(c.position - origin), toFloat(c.lookAt - origin), toFloat(c.up),
                  static_cast<float>(c.fovDeg), c.width, c.height, c.projection);
}

// Why the scene needs polarized transport, the first reason in this order; empty: it does not.
std::string polarizationReason(const SceneDescription& d) {
    for (const Material& m : d.materials)
        if (m.isPolarizedEmitter()) return "material '" + m.name + "' emits polarized light";
    for (const Material& m : d.materials)
        if (m.polarizes()) return "material '" + m.name + "' polarizes light";
    if (dot(d.camera.analyzerAxis, d.camera.analyzerAxis) > 0)
        return "the camera looks through a polarizer";
    if (d.forcePolarized) return "render.polarization is on";
    return {};
}

TransportAnalysis analyseTransport(const SceneDescription& d, bool noLights) {
    TransportAnalysis t;
    int delta = 0, diffuse = 0;
    bool nonConvexDiffuse = false, cameraInsideDiffuseSphere = false;
    for (const ObjectDesc& o : d.objects) {
        const Material& m = d.materials[o.material];
        if (m.isDelta()) ++delta;
        if (m.scattersDiffusely()) {
            ++diffuse;
            if (!o.convex) nonConvexDiffuse = true;
            if (o.kind == ObjectDesc::Kind::Sphere &&
                length(d.camera.position - o.center) < o.radius)
                cameraInsideDiffuseSphere = true;
        }
    }
    t.polarizedReason = polarizationReason(d);
    t.polarized = !t.polarizedReason.empty();
    if (noLights) {
        t.causticsReason = t.indirectReason = "the scene has no light";
        return t;
    }
    t.caustics = delta > 0 && diffuse > 0;
    t.causticsReason =
        t.caustics ? "delta surfaces (mirror, glass, coating) and diffusely scattering surfaces"
                   : (delta == 0 ? "no delta surface" : "no diffusely scattering surface");
    t.indirect = diffuse >= 2 || (diffuse >= 1 && delta > 0) || nonConvexDiffuse ||
                 cameraInsideDiffuseSphere;
    t.indirectReason =
        t.indirect ? (diffuse >= 2 ? "several diffusely scattering objects"
                                   : "a diffusely scattering object can light itself or be relit")
                   : (diffuse == 0 ? "no diffusely scattering surface"
                                   : "a single convex diffuse object with nothing to relight it");
    return t;
}

// Triangle mesh: translated in double, narrowed to float, without what Embree cannot use
// (degenerate triangles, reported); nothing when no triangle is left.
std::optional<TriangleMesh> renderMesh(const ObjectDesc& o, Vec3d origin, bool emissive,
                                       SceneBuildReport* rep) {
    TriangleMesh m;
    m.positions.reserve(o.mesh.positions.size());
    for (size_t i = 0; i < o.mesh.positions.size(); ++i) {
        const Vec3d& p = o.mesh.positions[i];
        if (!isFinite(p))
            throw InputError(o.name + ": vertex " + std::to_string(i) +
                             " is not finite (NaN or Inf)");
        m.positions.push_back(toFloat(p - origin));
    }
    if (o.mesh.normals.size() == o.mesh.positions.size()) m.normals = o.mesh.normals;
    if (o.mesh.uvs.size() == o.mesh.positions.size()) m.uvs = o.mesh.uvs;
    size_t dropped = 0;
    for (const auto& t : o.mesh.triangles) {
        for (uint32_t k : t)
            if (k >= m.positions.size())
                throw InputError(o.name + ": triangle index " + std::to_string(k) +
                                 " out of range (" + std::to_string(m.positions.size()) +
                                 " vertices)");
        const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
        const Vec3 n = cross(b - a, c - a);
        if (!(lengthSquared(n) > 0.f) || !isFinite(n)) {
            ++dropped;
            continue;
        }
        m.triangles.push_back(t);
    }
    if (dropped > 0) {
        rep->degenerateTrianglesDropped += dropped;
        rep->warnings.push_back(o.name + ": dropped " + std::to_string(dropped) +
                                " degenerate triangle(s) (zero area)");
    }
    if (m.triangles.empty()) {
        rep->warnings.push_back(o.name + ": no triangles left, object ignored");
        return std::nullopt;
    }
    m.faceNormals.reserve(m.triangles.size());
    for (const auto& t : m.triangles) {
        const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
        m.faceNormals.push_back(normalize(cross(b - a, c - a)));
    }
    if (emissive) {
        m.positionsD.reserve(o.mesh.positions.size());
        for (const Vec3d& p : o.mesh.positions) m.positionsD.push_back(p - origin);
    }
    return m;
}

/// A lamp whose output depends on its burning position (LM-63's TILT data): the factor at the
/// luminaire's tilt, the angle of its up axis from the vertical, linear between the file's
/// angles and held beyond them.
double luminaireTiltFactor(const LightDesc& l) {
    const auto& a = l.luminaire->data().tiltAngles;
    const auto& f = l.luminaire->data().tiltFactors;
    if (a.empty()) return 1.0;
    const Vec3 x = normalize(toFloat(l.aim)), u = toFloat(l.up);
    const Vec3 z = normalize(u - x * dot(u, x));
    const double tilt = std::acos(std::clamp<double>(z.z, -1.0, 1.0)) * (180.0 / std::numbers::pi);
    if (tilt <= a.front()) return f.front();
    for (size_t i = 1; i < a.size(); ++i)
        if (tilt <= a[i])
            return f[i - 1] + (f[i] - f[i - 1]) * (tilt - a[i - 1]) / (a[i] - a[i - 1]);
    return f.back();
}

Light renderLight(const LightDesc& l, Vec3d origin) {
    switch (l.type) {
        case LightDesc::Type::Point:
            return PointLight{toFloat(l.position - origin), l.intensity};
        case LightDesc::Type::Spot:
            return SpotLight{toFloat(l.position - origin), toFloat(normalize(l.direction)),
                             l.intensity, static_cast<float>(std::cos(degToRad(l.innerDeg))),
                             static_cast<float>(std::cos(degToRad(l.outerDeg)))};
        case LightDesc::Type::Sun:
            return SunLight::make(toFloat(normalize(l.direction)), l.illuminance,
                                  l.angularDiameterDeg);
        case LightDesc::Type::UniformSky:
            return UniformSkyLight{l.luminance};
        case LightDesc::Type::EnvMap:
            break;
        case LightDesc::Type::Luminaire:
            return LuminaireLight(l.luminaire, toFloat(l.position - origin), toFloat(l.aim),
                                  toFloat(l.up), l.color / l.color.luminance(),
                                  static_cast<float>(l.multiplier * luminaireTiltFactor(l)));
    }
    return EnvMapLight(l.envmap, static_cast<float>(l.scale));
}

}  // namespace

void Scene::Bounds::grow(Vec3 p, bool delta) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    if (delta)
        for (int i = 0; i < 3; ++i)
            dlo[i] = std::min(dlo[i], p[i]), dhi[i] = std::max(dhi[i], p[i]);
}

uint32_t Scene::addSphere(const ObjectDesc& o, GeomInfo gi, Bounds* b) {
    const Material& mat = m_materials[gi.material];
    if (!isFinite(o.center) || !std::isfinite(o.radius))
        throw InputError(o.name + ": sphere centre and radius must be finite");
    if (!(o.radius > 0)) throw InputError(o.name + ".radius: must be > 0");
    m_spheres.push_back({toFloat(o.center - m_origin), static_cast<float>(o.radius)});
    gi.sphere = &m_spheres.back();
    b->grow(gi.sphere->center - Vec3(1, 1, 1) * gi.sphere->radius, mat.isDelta());
    b->grow(gi.sphere->center + Vec3(1, 1, 1) * gi.sphere->radius, mat.isDelta());
    const uint32_t id = m_embree.addSphere(gi.sphere);
    if (mat.isEmissive()) {
        gi.light = static_cast<int32_t>(m_lights.size());
        m_lights.emplace_back(AreaLight(gi.sphere, &mat));
    }
    if (m_geoms.size() <= id) m_geoms.resize(id + 1);
    m_geoms[id] = gi;
    return id;
}

uint32_t Scene::addMesh(TriangleMesh m, GeomInfo gi, Bounds* b) {
    const Material& mat = m_materials[gi.material];
    for (const auto& t : m.triangles)
        for (uint32_t k : t) b->grow(m.positions[k], mat.isDelta());
    m_triangleCount += m.triangles.size();
    m_meshes.push_back(std::move(m));
    gi.mesh = &m_meshes.back();
    auto& hitTris = m_hitTriangles.emplace_back();
    hitTris.reserve(gi.mesh->triangles.size());
    for (size_t i = 0; i < gi.mesh->triangles.size(); ++i) {
        const auto& t = gi.mesh->triangles[i];
        hitTris.push_back({gi.mesh->positions[t[0]], gi.mesh->positions[t[1]],
                           gi.mesh->positions[t[2]], gi.mesh->faceNormals[i]});
    }
    gi.triangles = hitTris.data();
    gi.perVertexAttributes = !gi.mesh->normals.empty() || (gi.textured && !gi.mesh->uvs.empty());
    const uint32_t id = m_embree.addMesh(*gi.mesh);
    if (mat.isEmissive()) {
        gi.light = static_cast<int32_t>(m_lights.size());
        m_lights.emplace_back(AreaLight(gi.mesh, &mat));
    }
    if (m_geoms.size() <= id) m_geoms.resize(id + 1);
    m_geoms[id] = gi;
    return id;
}

void Scene::addObject(const ObjectDesc& o, Bounds* b, SceneBuildReport* rep) {
    if (o.material >= m_materials.size())
        throw InputError(o.name + ": material index out of range");
    const Material& mat = m_materials[o.material];
    m_windows = m_windows || mat.isWindow();
    GeomInfo gi;
    gi.material = o.material;
    gi.textured = mat.texture != nullptr;
    uint32_t id;
    if (o.kind == ObjectDesc::Kind::Sphere) {
        id = addSphere(o, gi, b);
    } else {
        std::optional<TriangleMesh> m = renderMesh(o, m_origin, mat.isEmissive(), rep);
        if (!m) return;
        rep->triangles += m->triangles.size();
        id = addMesh(std::move(*m), gi, b);
    }
    if (m_geomNames.size() <= id) m_geomNames.resize(id + 1);
    m_geomNames[id] = o.name;
}

void Scene::addLights(const std::vector<LightDesc>& lights, bool cameraSeesSunDisc) {
    for (size_t i = 0; i < lights.size(); ++i) {
        checkLightDesc(lights[i], "lights[" + std::to_string(i) + "]");
        m_lights.push_back(renderLight(lights[i], m_origin));
    }
    std::vector<double> power;
    for (size_t i = 0; i < m_lights.size(); ++i) {
        power.push_back(lightPower(m_lights[i], m_radius));
        if (!isInfinite(m_lights[i])) continue;
        m_infinite.push_back(static_cast<uint32_t>(i));
        if (cameraSeesSunDisc || !std::holds_alternative<SunLight>(m_lights[i]))
            m_infiniteSeen.push_back(static_cast<uint32_t>(i));
    }
    m_lightSelection = Distribution1D(std::move(power));
    m_directLights = DirectLightSelector(&m_lights, &m_lightSelection);
}

std::unique_ptr<Scene> Scene::build(const SceneDescription& desc, SceneBuildReport* report) {
    SceneBuildReport localReport;
    SceneBuildReport& rep = report ? *report : localReport;
    std::unique_ptr<Scene> s(new Scene());
    s->m_origin = desc.camera.position;
    s->m_camera = buildCamera(desc.camera, s->m_origin);
    s->m_materials = desc.materials;
    if (desc.objects.empty() && desc.lights.empty())
        throw InputError("scene is empty: no objects and no lights");

    Bounds b;
    for (const ObjectDesc& o : desc.objects) s->addObject(o, &b, &rep);
    s->m_embree.commit();
    if (b.lo.x <= b.hi.x) {
        s->m_radius = std::max(1e-6f, 0.5f * length(b.hi - b.lo));
        s->m_center = (b.lo + b.hi) * 0.5f;
    }
    if (b.dlo.x <= b.dhi.x) {
        s->m_deltaRadius = std::max(1e-6f, 0.5f * length(b.dhi - b.dlo));
        s->m_deltaCenter = (b.dlo + b.dhi) * 0.5f;
    }
    s->addLights(desc.lights, desc.cameraSeesSunDisc);
    if (s->m_lights.empty())
        rep.warnings.push_back("the scene has no light: the image will be black");
    s->m_transport = analyseTransport(desc, s->m_lights.empty());
    for (size_t i = 0; i < s->m_lights.size(); ++i)
        if (isInfinite(s->m_lights[i]) && s->m_lightSelection.pmf(i) > 0.f)
            s->m_transport.lightsAtInfinity = true;
    s->m_analyzerAxis = toFloat(desc.camera.analyzerAxis);
    s->m_analyzerTransmittance = desc.camera.analyzerTransmittance;
    s->m_analyzerExtinction = desc.camera.analyzerExtinction;
    return s;
}

bool Scene::intersect(const Ray& ray, SurfaceHit* h) const {
    RayHit rh;
    if (!m_embree.intersect(ray, &rh)) return false;
    reconstructHit(ray, rh, h);
    return true;
}

void Scene::intersectPacket(const Ray* rays, int n, SurfaceHit* hits, bool* found) const {
    RayHit rh[EmbreeScene::kPacketSize];
    m_embree.intersectPacket(rays, n, rh);
    for (int i = 0; i < n; ++i) {
        found[i] = rh[i].geomId != kInvalidId;
        if (found[i]) reconstructHit(rays[i], rh[i], &hits[i]);
    }
}

void Scene::reconstructHit(const Ray& ray, const RayHit& rh, SurfaceHit* h) const {
    const GeomInfo& g = m_geoms[rh.geomId];
    h->t = rh.t;
    h->geomId = rh.geomId;
    h->primId = rh.primId;
    h->materialId = g.material;
    h->lightId = g.light;
    if (g.triangles) {
        const HitTriangle& tr = g.triangles[rh.primId];
        const float b1 = rh.u, b2 = rh.v, b0 = 1.f - b1 - b2;
        h->p = tr.p0 * b0 + tr.p1 * b1 + tr.p2 * b2;
        // pbrt-v4's bound for barycentric interpolation, doubled to cover Embree's own
        // float arithmetic when the next ray is tested against this triangle.
        h->pError = (abs(tr.p0 * b0) + abs(tr.p1 * b1) + abs(tr.p2 * b2)) * (2.f * gammaBound(7));
        h->ng = h->ns = tr.ng;
        h->uv = {b1, b2};
        if (g.perVertexAttributes) {
            const auto& tri = g.mesh->triangles[rh.primId];
            if (!g.mesh->normals.empty()) {
                const Vec3 n = g.mesh->normals[tri[0]] * b0 + g.mesh->normals[tri[1]] * b1 +
                               g.mesh->normals[tri[2]] * b2;
                if (lengthSquared(n) > 0.f) h->ns = faceForward(normalize(n), h->ng);
            }
            if (g.textured && !g.mesh->uvs.empty()) {
                const Vec2 t0 = g.mesh->uvs[tri[0]], t1 = g.mesh->uvs[tri[1]],
                           t2 = g.mesh->uvs[tri[2]];
                h->uv = {t0.x * b0 + t1.x * b1 + t2.x * b2, t0.y * b0 + t1.y * b1 + t2.y * b2};
            }
        }
    } else {
        const Sphere& sp = *g.sphere;
        // Re-project onto the sphere (pbrt-v4): the error is then a few ulps of |p|.
        const Vec3d pd = toDouble(ray.o) + toDouble(ray.d) * static_cast<double>(rh.t);
        const Vec3d n = normalize(pd - toDouble(sp.center));
        h->p = toFloat(toDouble(sp.center) + n * static_cast<double>(sp.radius));
        h->pError = (abs(h->p) + abs(sp.center)) * (2.f * gammaBound(5));
        h->ng = h->ns = toFloat(n);
        h->uv = g.textured ? Vec2{std::atan2(h->ng.y, h->ng.x) / (2.f * kPi) + 0.5f,
                                  safeAcos(h->ng.z) / kPi}
                           : Vec2{};
    }
}

std::optional<Ray> Scene::shadowRay(const SurfaceHit& from, const LightSample& ls) const {
    Ray r;
    r.o = offsetRayOrigin(from.p, from.pError, from.ng, ls.wi);
    if (std::isinf(ls.dist)) {
        r.d = ls.wi;
        r.tMax = kInf;
        return r;
    }
    const Vec3 target =
        ls.onSurface ? offsetRayOrigin(ls.pLight, ls.errLight, ls.nLight, -ls.wi) : ls.pLight;
    const Vec3 d = target - r.o;
    const float dist = length(d);
    if (!(dist > 0.f)) return std::nullopt;
    r.d = d / dist;
    r.tMax = dist * (1.f - 1e-6f);
    return r;
}

}  // namespace imphoton
