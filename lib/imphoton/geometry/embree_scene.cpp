#include "imphoton/geometry/embree_scene.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace imphoton {

void enableFlushToZero() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

namespace {

// Embree errors are programming errors here (bad buffers, wrong state). The callback runs
// inside Embree's C code, where throwing is not allowed; the message is kept and raised from
// commit() instead.
void errorCallback(void* user, RTCError code, const char* str) {
    auto* message = static_cast<std::string*>(user);
    if (message->empty())
        *message =
            "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : "");
}

// Ray–sphere intersection in double precision with the numerically stable form of
// Haines et al., Ray Tracing Gems ch. 7: the discriminant is computed from the distance of
// the centre to the ray line, not from b^2 - 4ac.
bool intersectSphere(const Sphere& s, const double o[3], const double d[3], double tMin,
                     double tMax, double* tHit) {
    const double f[3] = {o[0] - double{s.center.x}, o[1] - double{s.center.y},
                         o[2] - double{s.center.z}};
    const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double bp = -(f[0] * d[0] + f[1] * d[1] + f[2] * d[2]);
    const double l[3] = {f[0] + bp / a * d[0], f[1] + bp / a * d[1], f[2] + bp / a * d[2]};
    const double r = double{s.radius};
    const double disc = a * (r * r - (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]));
    if (disc < 0) return false;
    const double sq = std::sqrt(disc);
    const double q = bp + std::copysign(sq, bp);
    double t0 = q / a, t1 = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - r * r) / q;
    if (q == 0) t0 = t1 = 0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 >= tMin && t0 < tMax) {
        *tHit = t0;
        return true;
    }
    if (t1 >= tMin && t1 < tMax) {
        *tHit = t1;
        return true;
    }
    return false;
}

// Ray i of an Embree ray packet against the sphere, in double; o and d receive the ray.
bool intersectSphereN(const Sphere& s, RTCRayN* ray, unsigned N, unsigned i, double o[3],
                      double d[3], double* t) {
    o[0] = RTCRayN_org_x(ray, N, i), o[1] = RTCRayN_org_y(ray, N, i),
    o[2] = RTCRayN_org_z(ray, N, i);
    d[0] = RTCRayN_dir_x(ray, N, i), d[1] = RTCRayN_dir_y(ray, N, i),
    d[2] = RTCRayN_dir_z(ray, N, i);
    return intersectSphere(s, o, d, RTCRayN_tnear(ray, N, i), RTCRayN_tfar(ray, N, i), t);
}

void sphereBounds(const RTCBoundsFunctionArguments* args) {
    const auto* s = static_cast<const Sphere*>(args->geometryUserPtr);
    // Pad by a relative ulp so float rounding of the box never clips the sphere.
    const float pad = s->radius * 1e-6f + 1e-30f;
    args->bounds_o->lower_x = s->center.x - s->radius - pad;
    args->bounds_o->lower_y = s->center.y - s->radius - pad;
    args->bounds_o->lower_z = s->center.z - s->radius - pad;
    args->bounds_o->upper_x = s->center.x + s->radius + pad;
    args->bounds_o->upper_y = s->center.y + s->radius + pad;
    args->bounds_o->upper_z = s->center.z + s->radius + pad;
}

void sphereIntersect(const RTCIntersectFunctionNArguments* args) {
    const auto* s = static_cast<const Sphere*>(args->geometryUserPtr);
    RTCRayHitN* rh = args->rayhit;
    RTCRayN* ray = RTCRayHitN_RayN(rh, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(rh, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        double o[3], d[3], t;
        if (!intersectSphereN(*s, ray, args->N, i, o, d, &t)) continue;
        RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
        RTCHitN_Ng_x(hit, args->N, i) = static_cast<float>(o[0] + t * d[0] - double{s->center.x});
        RTCHitN_Ng_y(hit, args->N, i) = static_cast<float>(o[1] + t * d[1] - double{s->center.y});
        RTCHitN_Ng_z(hit, args->N, i) = static_cast<float>(o[2] + t * d[2] - double{s->center.z});
        RTCHitN_u(hit, args->N, i) = 0.f;
        RTCHitN_v(hit, args->N, i) = 0.f;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

void sphereOccluded(const RTCOccludedFunctionNArguments* args) {
    const auto* s = static_cast<const Sphere*>(args->geometryUserPtr);
    RTCRayN* ray = args->ray;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        double o[3], d[3], t;
        if (intersectSphereN(*s, ray, args->N, i, o, d, &t)) RTCRayN_tfar(ray, args->N, i) = -kInf;
    }
}

// Packets are only built from rays that travel together.
RTCIntersectContext coherentContext() {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return ctx;
}

// The n rays of a packet and its valid mask; lanes past n repeat ray 0, masked off.
void setPacket(RTCRay8& p, int* valid, const Ray* rays, int n) {
    for (int i = 0; i < EmbreeScene::kPacketSize; ++i) {
        valid[i] = i < n ? -1 : 0;
        const Ray& r = rays[i < n ? i : 0];
        p.org_x[i] = r.o.x;
        p.org_y[i] = r.o.y;
        p.org_z[i] = r.o.z;
        p.dir_x[i] = r.d.x;
        p.dir_y[i] = r.d.y;
        p.dir_z[i] = r.d.z;
        p.tnear[i] = 0.f;
        p.tfar[i] = r.tMax;
        p.time[i] = 0.f;
        p.mask[i] = 0xffffffffu;
        p.id[i] = static_cast<unsigned>(i);
        p.flags[i] = 0;
    }
}

}  // namespace

struct EmbreeScene::Impl {
    std::string error;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
};

EmbreeScene::EmbreeScene() : m_impl(std::make_unique<Impl>()) {
    m_impl->device = rtcNewDevice("verbose=0");
    if (!m_impl->device) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(m_impl->device, errorCallback, &m_impl->error);
    m_impl->scene = rtcNewScene(m_impl->device);
    // ROBUST: no rays slipping through shared edges of neighbouring triangles (glass and
    // mirrors leak caustics otherwise; Embree 3 API manual, RTC_SCENE_FLAG_ROBUST).
    rtcSetSceneFlags(m_impl->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_impl->scene, RTC_BUILD_QUALITY_HIGH);
}

EmbreeScene::~EmbreeScene() {
    if (m_impl->scene) rtcReleaseScene(m_impl->scene);
    if (m_impl->device) rtcReleaseDevice(m_impl->device);
}

uint32_t EmbreeScene::addMesh(const TriangleMesh& mesh) {
    RTCGeometry g = rtcNewGeometry(m_impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        v[3 * i] = mesh.positions[i].x;
        v[3 * i + 1] = mesh.positions[i].y;
        v[3 * i + 2] = mesh.positions[i].z;
    }
    auto* idx = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                mesh.triangles.size()));
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) idx[3 * i + k] = mesh.triangles[i][k];
    rtcCommitGeometry(g);
    const uint32_t id = rtcAttachGeometry(m_impl->scene, g);
    rtcReleaseGeometry(g);
    return id;
}

uint32_t EmbreeScene::addSphere(const Sphere* sphere) {
    RTCGeometry g = rtcNewGeometry(m_impl->device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, 1);
    rtcSetGeometryUserData(g, const_cast<Sphere*>(sphere));
    rtcSetGeometryBoundsFunction(g, sphereBounds, nullptr);
    rtcSetGeometryIntersectFunction(g, sphereIntersect);
    rtcSetGeometryOccludedFunction(g, sphereOccluded);
    rtcCommitGeometry(g);
    const uint32_t id = rtcAttachGeometry(m_impl->scene, g);
    rtcReleaseGeometry(g);
    return id;
}

void EmbreeScene::commit() {
    rtcCommitScene(m_impl->scene);
    if (!m_impl->error.empty()) throw std::runtime_error(m_impl->error);
}

bool EmbreeScene::intersect(const Ray& ray, RayHit* out) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = ray.o.x;
    rh.ray.org_y = ray.o.y;
    rh.ray.org_z = ray.o.z;
    rh.ray.dir_x = ray.d.x;
    rh.ray.dir_y = ray.d.y;
    rh.ray.dir_z = ray.d.z;
    rh.ray.tnear = 0.f;
    rh.ray.tfar = ray.tMax;
    rh.ray.time = 0.f;
    rh.ray.mask = 0xffffffffu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_impl->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    out->t = rh.ray.tfar;
    out->geomId = rh.hit.geomID;
    out->primId = rh.hit.primID;
    out->u = rh.hit.u;
    out->v = rh.hit.v;
    return true;
}

void EmbreeScene::intersectPacket(const Ray* rays, int n, RayHit* hits) const {
    static_assert(kPacketSize == 8, "the packet is an RTCRayHit8");
    if (n <= 0) return;
    RTCIntersectContext ctx = coherentContext();
    alignas(32) int valid[kPacketSize];
    alignas(32) RTCRayHit8 rh;
    setPacket(rh.ray, valid, rays, n);
    for (int i = 0; i < kPacketSize; ++i) {
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, m_impl->scene, &ctx, &rh);
    for (int i = 0; i < n; ++i) {
        hits[i].geomId = rh.hit.geomID[i];
        if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        hits[i].t = rh.ray.tfar[i];
        hits[i].primId = rh.hit.primID[i];
        hits[i].u = rh.hit.u[i];
        hits[i].v = rh.hit.v[i];
    }
}

void EmbreeScene::occludedPacket(const Ray* rays, int n, bool* blocked) const {
    if (n <= 0) return;
    RTCIntersectContext ctx = coherentContext();
    alignas(32) int valid[kPacketSize];
    alignas(32) RTCRay8 r8;
    setPacket(r8, valid, rays, n);
    rtcOccluded8(valid, m_impl->scene, &ctx, &r8);
    for (int i = 0; i < n; ++i) blocked[i] = r8.tfar[i] < 0.f;
}

bool EmbreeScene::occluded(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.tnear = 0.f;
    r.tfar = ray.tMax;
    r.time = 0.f;
    r.mask = 0xffffffffu;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(m_impl->scene, &ctx, &r);
    return r.tfar < 0.f;
}

}  // namespace imphoton
