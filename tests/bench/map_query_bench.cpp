// The maps' acceleration structures against the alternatives the issue names, on the two
// queries the photon methods make (BENCHMARKS.md "Map structures"):
//   - photon gathering: all photons within r of a camera vertex (pm's map, cpim's caustic
//     map): the hash grid (maps/hash_grid.h) against a kd-tree (nanoflann) and Embree's BVH
//     with point queries;
//   - imphoton hits: all spheres that contain a light-path hit, radii spread over a decade
//     (cpim's imphoton map): the octave grids (maps/imphoton_map.h) against Embree's BVH
//     over the spheres' boxes with point queries.
// Build and query are timed separately, one thread (the maps are built once per phase, and
// queries run in the integrators' parallel loops). The content is traced in the Cornell
// scene (Workload below): points on surfaces, clustered where light and camera go.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cmath>
#include <nanoflann.hpp>
#include <vector>

#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/maps/imphoton_map.h"
#include "imphoton/maps/photon_map.h"
#include "imphoton/scenefile/scene_file.h"

using namespace imphoton;

namespace {

// One phase's worth of map content and queries, traced in the Cornell scene at 128 x 128 and
// 4 samples per pixel with the renderers' own rules (the first phase's radii):
//   - photons: every non-delta light-path hit after the first (pm), gathered at each camera
//     sample's first hit within 2 pixel footprints;
//   - imphotons: a sphere at each camera path's second hit (one cosine bounce), radius 1
//     footprint at the unfolded path length; hit by the non-delta light-path hits after the
//     first of 17 000 light paths (cpim's balanced count there).
struct Workload {
    std::vector<Vec3> photons, gathers, imphotons, hits;
    std::vector<float> gatherRadius, imphotonRadius;
    Workload() {
        scenefile::SceneFile sf =
            scenefile::loadSceneFile(std::string(IMPHOTON_DATA_DIR) + "/scenes/cornell.json", {});
        sf.scene.camera.width = sf.scene.camera.height = 128;
        const auto scene = Scene::build(sf.scene);
        const Camera& cam = scene->camera();
        const float footprint = std::sqrt(cam.pixelSolidAngle());
        Pcg32 rng(3, 1);
        for (int y = 0; y < cam.height(); ++y)
            for (int x = 0; x < cam.width(); ++x)
                for (int k = 0; k < 4; ++k) {
                    const Ray r = *cam.generateRay(x + rng.uniform(), y + rng.uniform());
                    SurfaceHit h1, h2;
                    if (!scene->intersect(r, &h1)) continue;
                    gathers.push_back(h1.p);
                    gatherRadius.push_back(2.f * footprint * h1.t);
                    const Frame f = Frame::fromNormal(faceForward(h1.ng, -r.d));
                    const Vec3 d =
                        f.toWorld(sampleCosineHemisphere({rng.uniform(), rng.uniform()}));
                    if (!scene->intersect(scene->spawnRay(h1, d), &h2)) continue;
                    imphotons.push_back(h2.p);
                    imphotonRadius.push_back(footprint * (h1.t + h2.t));
                }
        auto lightHits = [&](size_t paths, std::vector<Vec3>& out) {
            for (size_t i = 0; i < paths; ++i) {
                Pcg32 lr = Pcg32::forPath(3, 2, i);
                auto e = emitLightPath(*scene, lr);
                if (!e) continue;
                Ray ray = e->ray;
                Rgb beta = e->beta;
                for (int depth = 0; depth < 64; ++depth) {
                    SurfaceHit h;
                    if (!scene->intersect(ray, &h)) break;
                    const SurfaceBsdf bsdf{scene->material(h.materialId).bsdfAt(h.uv),
                                           Frame::fromNormal(h.ns)};
                    if (isAbsorber(bsdf.bsdf)) break;
                    if (depth > 0 && !bsdf.isDelta()) out.push_back(h.p);
                    const auto next = scatterLightPath(*scene, h, bsdf, ray.d, beta, lr);
                    if (!next) break;
                    ray = *next;
                }
            }
        };
        lightHits(65536 * 2, photons);  // pm's balance takes ~2 light paths per sample there
        lightHits(17000, hits);
    }
};

const Workload& workload() {
    static const Workload w;
    return w;
}

void describe(benchmark::State& st, size_t stored, size_t queries) {
    st.counters["stored"] = static_cast<double>(stored);
    st.counters["queries"] = static_cast<double>(queries);
}

// ---- photon gathering --------------------------------------------------------------------

PhotonMap hashGridPhotons(const std::vector<Vec3>& p, float typicalRadius) {
    PhotonMap m;
    for (const Vec3& x : p) m.add(x, Photon{Rgb(1.f), 0, 0});
    m.build(typicalRadius);
    return m;
}

float mean(const std::vector<float>& v) {
    double s = 0;
    for (float x : v) s += double{x};
    return static_cast<float>(s / static_cast<double>(v.size()));
}

void BM_PhotonGather_HashGrid(benchmark::State& st) {
    const Workload& w = workload();
    describe(st, w.photons.size(), w.gathers.size());
    const float typical = mean(w.gatherRadius);
    for (auto _ : st) {
        if (st.range(0) == 0) {
            benchmark::DoNotOptimize(hashGridPhotons(w.photons, typical).size());
            continue;
        }
        st.PauseTiming();
        const PhotonMap m = hashGridPhotons(w.photons, typical);
        st.ResumeTiming();
        size_t found = 0;
        for (size_t i = 0; i < w.gathers.size(); ++i)
            m.forEachWithin(w.gathers[i], w.gatherRadius[i],
                            [&](uint32_t, const Photon&) { ++found; });
        st.counters["found"] = static_cast<double>(found);
    }
}

struct Cloud {
    const std::vector<Vec3>* p;
    size_t kdtree_get_point_count() const { return p->size(); }
    float kdtree_get_pt(size_t i, size_t d) const { return (*p)[i][static_cast<int>(d)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3>;

void BM_PhotonGather_KdTree(benchmark::State& st) {
    const Workload& w = workload();
    describe(st, w.photons.size(), w.gathers.size());
    const Cloud cloud{&w.photons};
    const nanoflann::SearchParams params(32, 0.f, false);  // unsorted results
    for (auto _ : st) {
        if (st.range(0) == 0) {
            KdTree t(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
            t.buildIndex();
            benchmark::DoNotOptimize(&t);
            continue;
        }
        st.PauseTiming();
        KdTree t(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        t.buildIndex();
        std::vector<std::pair<uint32_t, float>> hits;
        st.ResumeTiming();
        size_t found = 0;
        for (size_t i = 0; i < w.gathers.size(); ++i) {
            const Vec3 q = w.gathers[i];
            const float qp[3] = {q.x, q.y, q.z};
            found += t.radiusSearch(qp, w.gatherRadius[i] * w.gatherRadius[i], hits, params);
        }
        st.counters["found"] = static_cast<double>(found);
    }
}

// Embree user geometry: points (photons) or spheres (imphotons) as boxes, found by
// rtcPointQuery; the query function does the exact test.
struct EmbreeSet {
    const std::vector<Vec3>* centers;
    const std::vector<float>* radii;  // nullptr: points
    RTCDevice device = rtcNewDevice("threads=1");
    RTCScene scene = rtcNewScene(device);

    EmbreeSet(const std::vector<Vec3>& c, const std::vector<float>* r) : centers(&c), radii(r) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(c.size()));
        rtcSetGeometryUserData(g, this);
        rtcSetGeometryBoundsFunction(
            g,
            [](const RTCBoundsFunctionArguments* a) {
                const auto* s = static_cast<const EmbreeSet*>(a->geometryUserPtr);
                const Vec3 p = (*s->centers)[a->primID];
                const float r = s->radii ? (*s->radii)[a->primID] : 0.f;
                a->bounds_o->lower_x = p.x - r, a->bounds_o->lower_y = p.y - r;
                a->bounds_o->lower_z = p.z - r, a->bounds_o->upper_x = p.x + r;
                a->bounds_o->upper_y = p.y + r, a->bounds_o->upper_z = p.z + r;
            },
            nullptr);
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
        rtcCommitScene(scene);
    }
    ~EmbreeSet() {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }

    struct Query {
        const EmbreeSet* set;
        size_t found = 0;
    };
    // Photons within the query radius.
    static bool within(RTCPointQueryFunctionArguments* a) {
        auto* q = static_cast<Query*>(a->userPtr);
        const Vec3 p = (*q->set->centers)[a->primID];
        const Vec3 d = p - Vec3{a->query->x, a->query->y, a->query->z};
        if (lengthSquared(d) < a->query->radius * a->query->radius) ++q->found;
        return false;
    }
    // Spheres that contain the query point (radius 0).
    static bool containing(RTCPointQueryFunctionArguments* a) {
        auto* q = static_cast<Query*>(a->userPtr);
        const Vec3 p = (*q->set->centers)[a->primID];
        const float r = (*q->set->radii)[a->primID];
        const Vec3 d = p - Vec3{a->query->x, a->query->y, a->query->z};
        if (lengthSquared(d) < r * r) ++q->found;
        return false;
    }
    size_t query(Vec3 x, float radius, RTCPointQueryFunction f) const {
        RTCPointQuery pq;
        pq.x = x.x, pq.y = x.y, pq.z = x.z, pq.time = 0.f, pq.radius = radius;
        RTCPointQueryContext ctx;
        rtcInitPointQueryContext(&ctx);
        Query q{this};
        rtcPointQuery(scene, &pq, &ctx, f, &q);
        return q.found;
    }
};

void BM_PhotonGather_EmbreeBvh(benchmark::State& st) {
    const Workload& w = workload();
    describe(st, w.photons.size(), w.gathers.size());
    for (auto _ : st) {
        if (st.range(0) == 0) {
            EmbreeSet e(w.photons, nullptr);
            benchmark::DoNotOptimize(&e);
            continue;
        }
        st.PauseTiming();
        const EmbreeSet e(w.photons, nullptr);
        st.ResumeTiming();
        size_t found = 0;
        for (size_t i = 0; i < w.gathers.size(); ++i)
            found += e.query(w.gathers[i], w.gatherRadius[i], EmbreeSet::within);
        st.counters["found"] = static_cast<double>(found);
    }
}

// ---- imphoton hits ----------------------------------------------------------------------

ImphotonMap octaveGrids(const std::vector<Vec3>& c, const std::vector<float>& r) {
    ImphotonMap m;
    for (size_t i = 0; i < c.size(); ++i) m.add(c[i], r[i], Imphoton{});
    m.build();
    return m;
}

void BM_ImphotonHits_OctaveGrids(benchmark::State& st) {
    const Workload& w = workload();
    describe(st, w.imphotons.size(), w.hits.size());
    for (auto _ : st) {
        if (st.range(0) == 0) {
            benchmark::DoNotOptimize(octaveGrids(w.imphotons, w.imphotonRadius).size());
            continue;
        }
        st.PauseTiming();
        const ImphotonMap m = octaveGrids(w.imphotons, w.imphotonRadius);
        st.ResumeTiming();
        size_t found = 0;
        for (const Vec3& x : w.hits) m.forEachContaining(x, [&](uint32_t) { ++found; });
        st.counters["found"] = static_cast<double>(found);
    }
}

void BM_ImphotonHits_EmbreeBvh(benchmark::State& st) {
    const Workload& w = workload();
    describe(st, w.imphotons.size(), w.hits.size());
    for (auto _ : st) {
        if (st.range(0) == 0) {
            EmbreeSet e(w.imphotons, &w.imphotonRadius);
            benchmark::DoNotOptimize(&e);
            continue;
        }
        st.PauseTiming();
        const EmbreeSet e(w.imphotons, &w.imphotonRadius);
        st.ResumeTiming();
        size_t found = 0;
        for (const Vec3& x : w.hits) found += e.query(x, 0.f, EmbreeSet::containing);
        st.counters["found"] = static_cast<double>(found);
    }
}

// Argument 0: build only; 1: the queries of one phase (build excluded).
BENCHMARK(BM_PhotonGather_HashGrid)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhotonGather_KdTree)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhotonGather_EmbreeBvh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImphotonHits_OctaveGrids)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImphotonHits_EmbreeBvh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
