#include "imphoton/integrators/cpim/light_guide.h"

#include <algorithm>
#include <numeric>

#include "imphoton/lights/emission.h"
#include "imphoton/lights/infinite_emission.h"

namespace imphoton {

namespace {

// Squared distance from c to the line through o along unit d.
float lineDistance2(Vec3 c, Vec3 o, Vec3 d) {
    const Vec3 w = c - o;
    return lengthSquared(w - d * dot(w, d));
}

struct Box {
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    void add(Vec3 p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    int longestAxis() const {
        const Vec3 e = hi - lo;
        return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    }
    float extent() const { return maxComponent(hi - lo); }
};

double discArea(float r) {
    return double{kPi} * double{r} * double{r};
}

}  // namespace

std::vector<ImphotonAim::Sphere> groupIntoSpheres(const std::vector<Vec3>& centers,
                                                  const std::vector<float>& radii,
                                                  size_t maxSpheres, float margin) {
    std::vector<ImphotonAim::Sphere> out;
    const size_t n = centers.size();
    if (n == 0 || maxSpheres == 0) return out;
    std::vector<uint32_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0u);
    // A node: a range of idx, its box and bounding sphere. The node of the largest points x
    // radius is split at the middle of its box's longest axis until there are maxSpheres:
    // populous wide groups are split first, and a far-off group or a lone point leaves the
    // group it was in at the first split of that group, instead of stretching a sphere over
    // the scene (each sphere's paths are spread over its whole disc).
    struct Node {
        size_t begin, end;
        Box box;
        Vec3 center;
        float reach;
    };
    auto makeNode = [&](size_t begin, size_t end) {
        Node nd{begin, end, {}, {}, 0.f};
        for (size_t i = begin; i < end; ++i) nd.box.add(centers[idx[i]]);
        nd.center = (nd.box.lo + nd.box.hi) * 0.5f;
        for (size_t i = begin; i < end; ++i)
            nd.reach = std::max(nd.reach, length(centers[idx[i]] - nd.center) + radii[idx[i]]);
        return nd;
    };
    auto priority = [](const Node& nd) {
        return static_cast<double>(nd.end - nd.begin) * double{nd.reach};
    };
    std::vector<Node> nodes{makeNode(0, n)};
    while (nodes.size() < maxSpheres) {
        // The largest node that can be split (ties: the first), then the split.
        size_t pick = nodes.size();
        for (size_t k = 0; k < nodes.size(); ++k) {
            const Node& nd = nodes[k];
            if (nd.end - nd.begin < 2 || nd.box.extent() <= 0.f) continue;
            if (pick == nodes.size() || priority(nd) > priority(nodes[pick])) pick = k;
        }
        if (pick == nodes.size()) break;
        const Node nd = nodes[pick];
        const int a = nd.box.longestAxis();
        const float mid = 0.5f * (nd.box.lo[a] + nd.box.hi[a]);
        const auto first = idx.begin() + static_cast<std::ptrdiff_t>(nd.begin);
        const auto cut =
            std::stable_partition(first, idx.begin() + static_cast<std::ptrdiff_t>(nd.end),
                                  [&](uint32_t i) { return centers[i][a] < mid; });
        size_t m = nd.begin + static_cast<size_t>(cut - first);
        // Rounding can put every point on one side of the middle: split the range in two.
        if (m == nd.begin || m == nd.end) m = nd.begin + (nd.end - nd.begin) / 2;
        nodes[pick] = makeNode(nd.begin, m);
        nodes.push_back(makeNode(m, nd.end));
    }
    for (const Node& nd : nodes)
        out.push_back({nd.center, margin * nd.reach,
                       static_cast<float>(nd.end - nd.begin) / static_cast<float>(n)});
    return out;
}

ImphotonAim ImphotonAim::of(const Scene& scene, const ImphotonMap& imphotons, LightGuide mode) {
    ImphotonAim a;
    a.m_sceneCenter = scene.center();
    a.m_sceneRadius = scene.radius();
    // auto leaves it off (light_guide.h: measured slower than the continued camera paths).
    if (mode != LightGuide::On || !scene.transport().lightsAtInfinity) return a;
    if (imphotons.size() == 0) return a;
    std::vector<Vec3> centers(imphotons.size());
    std::vector<float> radii(imphotons.size());
    for (uint32_t i = 0; i < imphotons.size(); ++i) {
        centers[i] = imphotons.center(i);
        radii[i] = imphotons.radius(i);
    }
    a.m_spheres = groupIntoSpheres(centers, radii, kMaxSpheres, kMargin);
    std::vector<double> w;
    for (const Sphere& s : a.m_spheres) w.push_back(s.weight);
    a.m_pick = Distribution1D(std::move(w));
    for (size_t k = 0; k < a.m_spheres.size(); ++k) {
        Sphere& s = a.m_spheres[k];
        s.weight = a.m_pick.pmf(k);
        // A disc of no area would carry infinite weight; the imphotons' radii keep it from
        // happening, this keeps it from happening whatever they are.
        s.radius = std::max(s.radius, 1e-6f * a.m_sceneRadius);
        // An imphoton of sphere k (a share w_k of them) gets w_k / (pi r_k²) of the aimed
        // paths per unit of disc area, against 1 / (pi R²) scene-wide.
        a.m_densityGain +=
            double{s.weight} * double{s.weight} * discArea(a.m_sceneRadius) / discArea(s.radius);
    }
    return a;
}

double ImphotonAim::density(Vec3 o, Vec3 d, int own) const {
    double p = 0;
    const float R = m_sceneRadius;
    if (lineDistance2(m_sceneCenter, o, d) < R * R) p += 1.0 / discArea(R);
    for (size_t k = 0; k < m_spheres.size(); ++k) {
        const Sphere& s = m_spheres[k];
        if (static_cast<int>(k) == own || lineDistance2(s.center, o, d) < s.radius * s.radius)
            p += double{s.weight} / discArea(s.radius);
    }
    return p;
}

float ImphotonAim::mainFactor(Vec3 o, Vec3 d) const {
    const double pMain = 1.0 / discArea(m_sceneRadius);
    return static_cast<float>(pMain / std::max(pMain, density(o, d, -1)));
}

std::optional<EmittedPath> ImphotonAim::emit(const Scene& scene, Pcg32& rng) const {
    const Distribution1D& sel = scene.lightSelection();
    if (sel.empty() || m_spheres.empty()) return std::nullopt;
    const size_t li = sel.sample(rng.uniform());
    const float pmf = sel.pmf(li);
    const Light& light = scene.lights()[li];
    if (pmf <= 0.f || !isInfinite(light)) return std::nullopt;
    const size_t k = m_pick.sample(rng.uniform());
    const Sphere& s = m_spheres[k];
    const auto es = sampleEmission(light, s.center, s.radius, rng);
    if (!es || es->weight.isBlack()) return std::nullopt;
    EmittedPath p;
    p.atInfinity = true;
    p.ray = startOutside(es->ray, scene.center(), scene.radius());
    // es->weight is Le / pdf_dir times the disc's area pi r_k²: the path's own density on
    // its disc, 1 / (pi r_k²), is replaced by both streams' p_main + q.
    const double invDensity =
        1.0 / (discArea(s.radius) * density(p.ray.o, p.ray.d, static_cast<int>(k)));
    p.beta = es->weight * static_cast<float>(invDensity / double{pmf});
    return p;
}

}  // namespace imphoton
