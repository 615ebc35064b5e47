#include "imphoton/integrators/cpim/first_vertex_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "imphoton/integrators/photon_common.h"
#include "imphoton/maps/oct.h"

namespace imphoton {

namespace {

// A group's kernel (see FilterGroup): o is inside when |d|² - (d.v)² < r², d = o.p - p, with
// v along the view's direction on the surface, |v|² = 1 - cos² theta: the ellipse of semi-axes
// r across and r / cos theta along.
struct Kernel {
    Vec3 p, n, v;
    float r2;
};

Kernel kernelOf(Vec3 p, Vec3 n, Vec3 wo, float r) {
    const float c = std::max(std::fabs(dot(n, wo)), 1.f / 16.f);
    const Vec3 t = wo - n * dot(n, wo);
    const float lt = length(t);
    const Vec3 v = lt > 1e-6f ? t * (std::sqrt(1.f - c * c) / lt) : Vec3{0, 0, 0};
    return {p, n, v, r * r};
}

// Whether a point p with normal n lies in kernel k: within it, on the same side of the same
// surface.
bool neighbours(Vec3 p, Vec3 n, const Kernel& k) {
    const Vec3 d = p - k.p;
    const float along = dot(d, k.v);
    return lengthSquared(d) - along * along < k.r2 && dot(n, k.n) >= 0.9f;
}

// A neighbourhood's sums: the light per unit of modulation and the samples that say
// anything about each channel (a zero throughput x albedo says nothing about its light).
struct Sums {
    Rgb camera, light[2], valid;
    void add(const FilterGroup& g) {
        camera += g.camera;
        light[0] += g.light[0];
        light[1] += g.light[1];
        valid += Rgb(g.valid[0], g.valid[1], g.valid[2]);
    }
};

}  // namespace

uint32_t FilterGroups::place(uint32_t pixel, int parity, Vec3 p, Vec3 n, Vec3 wo, float r) {
    std::vector<FilterGroup>& list = m_groups[parity];
    if (pixel != m_pixel) {
        m_pixel = pixel;
        m_pixelBegin[0] = m_groups[0].size();
        m_pixelBegin[1] = m_groups[1].size();
    }
    // A sample joins the first group whose kernel holds it (merging is the filter's own
    // neighbour test, made early).
    for (size_t g = m_pixelBegin[parity]; g < list.size(); ++g) {
        const FilterGroup& o = list[g];
        if (o.count >= UINT16_MAX) continue;
        if (neighbours(p, n, kernelOf(o.p, o.n, decodeOct(o.woOct), o.radius)))
            return static_cast<uint32_t>(g);
    }
    FilterGroup& g = list.emplace_back();
    g = FilterGroup{};
    g.p = p;
    g.n = n;
    g.radius = r;
    g.woOct = encodeOct(wo);
    g.pixel = pixel;
    return static_cast<uint32_t>(list.size() - 1);
}

void FilterGroups::add(int parity, uint32_t gi, const Rgb& m, const Rgb& camera,
                       const Rgb light[2]) {
    FilterGroup& g = m_groups[parity][gi];
    g.modulation += m;
    g.camera += demodulate(camera, m);
    g.light[0] += demodulate(light[0], m);
    g.light[1] += demodulate(light[1], m);
    for (int k = 0; k < 3; ++k) g.valid[k] += m[k] > 0.f ? 1 : 0;
    ++g.count;
    ++m_samples;
}

void FilterGroups::addLight(int parity, uint32_t gi, const Rgb light[2]) {
    FilterGroup& g = m_groups[parity][gi];
    g.light[0] += light[0];
    g.light[1] += light[1];
}

void FilterGroups::append(const FilterGroups& o) {
    for (int c = 0; c < 2; ++c)
        m_groups[c].insert(m_groups[c].end(), o.m_groups[c].begin(), o.m_groups[c].end());
    m_samples += o.m_samples;
    m_pixel = UINT32_MAX;
}

void FilterGroups::clear() {
    for (auto& l : m_groups) l.clear();
    m_samples = 0;
    m_pixel = UINT32_MAX;
}

void FilterGroups::truncate(size_t n0, size_t n1) {
    m_groups[0].resize(std::min(n0, m_groups[0].size()));
    m_groups[1].resize(std::min(n1, m_groups[1].size()));
}

FilterCounts filterFirstVertices(const FilterGroups& groups, float footprints, float invSpp,
                                 PhaseImage& out, QuarterSplit& quarters) {
    FilterCounts counts;
    if (groups.groups() == 0) return counts;
    const int w = out.width, h = out.height;
    const size_t nPixels = static_cast<size_t>(w) * h;

    // Per parity and pixel: its groups are [start[p], start[p + 1]).
    std::vector<uint32_t> start[2];
    for (int c = 0; c < 2; ++c) {
        start[c].assign(nPixels + 1, 0);
        for (const FilterGroup& g : groups.list(c)) ++start[c][g.pixel + 1];
        for (size_t p = 1; p <= nPixels; ++p) start[c][p] += start[c][p - 1];
    }
    counts.bytes = 2 * (nPixels + 1) * sizeof(uint32_t);

    // Candidates come from a window of pixels around the group's own, a few contiguous runs
    // of memory. The window reaches as far as the largest kernel spans in pixels: a kernel is
    // the footprint's shape, `footprints` pixel footprints across at x_1's distance and as
    // many along the foreshortened axis; a sample seen through a lens or a mirror may have
    // world-space neighbours outside it, and is filtered less. A sample is filtered
    // with the samples of its own parity only (see the header). Each row writes its own
    // pixels only, so rows run in parallel.
    const int reach = std::max(1, static_cast<int>(std::ceil(footprints)));
    const bool withBias = !out.bias.empty();
    std::vector<uint32_t> candidates(static_cast<size_t>(h), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y) {
            uint32_t tested = 0;
            const int y0 = std::max(0, y - reach), y1 = std::min(h - 1, y + reach);
            for (int c = 0; c < 2; ++c) {
                const std::vector<FilterGroup>& list = groups.list(c);
                const std::vector<uint32_t>& st = start[c];
                for (int x = 0; x < w; ++x) {
                    const size_t pix = static_cast<size_t>(y) * w + x;
                    const int x0 = std::max(0, x - reach), x1 = std::min(w - 1, x + reach);
                    for (uint32_t gi = st[pix]; gi < st[pix + 1]; ++gi) {
                        const FilterGroup& g = list[gi];
                        const Kernel kg = kernelOf(g.p, g.n, decodeOct(g.woOct), g.radius);
                        // The kernel's inner half, for the blur's bias (halfRadiusBias).
                        Kernel inner = kg;
                        inner.r2 *= 0.25f;
                        Sums a, ah;
                        for (int yy = y0; yy <= y1; ++yy) {
                            const size_t row = static_cast<size_t>(yy) * w;
                            const uint32_t j0 = st[row + x0], j1 = st[row + x1 + 1];
                            for (uint32_t j = j0; j < j1; ++j)
                                if (neighbours(list[j].p, list[j].n, kg)) {
                                    a.add(list[j]);
                                    if (withBias && neighbours(list[j].p, list[j].n, inner))
                                        ah.add(list[j]);
                                }
                            tested += j1 - j0;
                        }
                        // The group's share per unit of the neighbourhood's light. A group is
                        // its own neighbour: where its modulation is zero, so is its share.
                        const Rgb k = demodulate(g.modulation, a.valid) * invSpp;
                        const Rgb cam = a.camera * k, l0 = a.light[0] * k, l1 = a.light[1] * k;
                        const Rgb total = cam + l0 + l1;
                        if (!total.isFinite()) continue;
                        out.pixels[pix] += total;
                        if (withBias) {
                            const Rgb kh = demodulate(g.modulation, ah.valid) * invSpp;
                            const Rgb b =
                                halfRadiusBias(total, (ah.camera + ah.light[0] + ah.light[1]) * kh);
                            if (b.isFinite()) out.bias[pix] += b.luminance();
                        }
                        quarters.addCameraTerm(pix, c, double{cam.luminance()});
                        quarters.addLightTerm(pix, c, 0, double{l0.luminance()});
                        quarters.addLightTerm(pix, c, 1, double{l1.luminance()});
                    }
                }
            }
            candidates[static_cast<size_t>(y)] = tested;
        }
    });
    for (uint32_t c : candidates) counts.candidates += c;
    return counts;
}

}  // namespace imphoton
