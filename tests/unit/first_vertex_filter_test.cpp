// cpim's path-space filter at the first vertex (integrators/cpim/first_vertex_filter.h): what it
// must keep (the light field where it is uniform, texture, surfaces apart, the sample-parity
// halves) and what it must remove (noise).
#include "imphoton/integrators/cpim/first_vertex_filter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "imphoton/core/rng.h"

using namespace imphoton;

namespace {

constexpr int kW = 12, kH = 10, kSpp = 4;
constexpr float kFootprint = 0.01f;  // metres per pixel on the test planes

// One camera sample as the test describes it: first vertex, modulation and what its path
// found after the bounce (camera side alone, light-path halves 0 and 1).
struct Sample {
    Vec3 p, n{0, 0, 1}, wo{0, 0, 1};  // a frontal view unless a test says otherwise
    float radius = 2.5f * kFootprint;
    Rgb modulation, camera, light[2];
};

struct FilterBench {
    PhaseImage img;
    static constexpr std::array<double, 2> kPathsInHalf{50.0, 50.0};
    QuarterSplit quarters{kW, kH, kSpp, 100, kPathsInHalf};
    FilterGroups groups;
    FilterBench() {
        img.width = kW;
        img.height = kH;
        img.pixels.assign(kW * kH, Rgb());
        quarters.finishCameraPass();  // no camera-pass samples: the quarters start at zero
    }
    // A sample per (pixel, s) in pixel order, placed and added as cpim's camera pass does.
    void fill(const std::function<void(int x, int y, int s, Sample&)>& make) {
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                for (int s = 0; s < kSpp; ++s) {
                    Sample f;
                    make(x, y, s, f);
                    const uint32_t g = groups.place(static_cast<uint32_t>(y * kW + x), s & 1, f.p,
                                                    f.n, f.wo, f.radius);
                    groups.add(s & 1, g, f.modulation, f.camera, f.light);
                }
    }
    FilterCounts run(float footprints = 2.5f) {
        return filterFirstVertices(groups, footprints, 1.f / kSpp, img, quarters);
    }
};

Vec3 onPlaneZ(int x, int y, int s) {
    // Jittered inside the pixel, deterministically.
    return {(x + 0.25f + 0.5f * (s & 1)) * kFootprint, (y + 0.25f + 0.5f * (s >> 1)) * kFootprint,
            0.f};
}

void expectNear(const Rgb& a, const Rgb& b, float rel) {
    EXPECT_NEAR(a.r, b.r, rel * std::fabs(b.r) + 1e-7f);
    EXPECT_NEAR(a.g, b.g, rel * std::fabs(b.g) + 1e-7f);
    EXPECT_NEAR(a.b, b.b, rel * std::fabs(b.b) + 1e-7f);
}

}  // namespace

TEST(FirstVertexFilter, KeepsAUniformFieldAndEverySamplesOwnTexture) {
    // Every sample sees the same light per unit of albedo; their albedos differ. The filter
    // must return each sample's own albedo times that light: nothing blurred but noise.
    FilterBench t;
    Pcg32 rng = Pcg32::forPath(1, 0, 0);
    const Rgb eCamera(0.5f, 0.7f, 0.9f), eLight(2.f, 1.f, 0.25f);
    std::vector<Rgb> expected(kW * kH);
    t.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.modulation = Rgb(0.1f + 0.8f * rng.uniform(), 0.1f + 0.8f * rng.uniform(),
                           0.1f + 0.8f * rng.uniform());
        f.camera = f.modulation * eCamera;
        f.light[0] = f.modulation * eLight * 0.25f;
        f.light[1] = f.modulation * eLight * 0.75f;
        expected[y * kW + x] += f.modulation * (eCamera + eLight) * (1.f / kSpp);
    });
    const FilterCounts c = t.run();
    EXPECT_EQ(t.groups.samples(), static_cast<uint64_t>(kW * kH * kSpp));
    EXPECT_GT(c.candidates, t.groups.groups());
    for (int i = 0; i < kW * kH; ++i) expectNear(t.img.pixels[i], expected[i], 1e-5f);
}

TEST(FirstVertexFilter, DoesNotMixSurfacesThatFaceAwayOrLieBeyondTheRadius) {
    // Three surfaces interleaved on screen: plane z = 0 facing +z, the same plane seen from
    // below (facing -z), and a parallel plane 1 m behind. Each keeps its own light exactly.
    FilterBench t;
    const float e[3] = {1.f, 4.f, 9.f};
    t.fill([&](int x, int y, int s, Sample& f) {
        const int kind = (x + y) % 3;
        f.p = onPlaneZ(x, y, s);
        if (kind == 2) f.p.z = 1.f;
        f.n = {0, 0, kind == 1 ? -1.f : 1.f};
        f.modulation = Rgb(0.5f);
        f.camera = Rgb(0.5f * e[kind]);
    });
    t.run();
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            expectNear(t.img.pixels[y * kW + x], Rgb(0.5f * e[(x + y) % 3]), 1e-5f);
}

TEST(FirstVertexFilter, FiltersWithinEachSampleParitySoThatTheQuartersStaySplit) {
    // Parity-0 samples see 1 per unit albedo, parity-1 samples 3: averaging across parities
    // would give 2 everywhere. The image and the camera halves of the quarters must keep them.
    FilterBench t;
    const Rgb m(0.4f);
    t.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.modulation = m;
        f.camera = m * ((s & 1) ? 3.f : 1.f);
    });
    t.run();
    const std::vector<float> q = t.quarters.take();
    ASSERT_EQ(q.size(), 4u * kW * kH);
    for (int i = 0; i < kW * kH; ++i) {
        expectNear(t.img.pixels[i], m * 2.f, 1e-5f);
        // Q[c][l] at 2 c + l: camera terms belong to both light halves.
        EXPECT_NEAR(q[4 * i + 0], m.luminance() * 1.f, 1e-5f);
        EXPECT_NEAR(q[4 * i + 1], m.luminance() * 1.f, 1e-5f);
        EXPECT_NEAR(q[4 * i + 2], m.luminance() * 3.f, 1e-5f);
        EXPECT_NEAR(q[4 * i + 3], m.luminance() * 3.f, 1e-5f);
    }
}

TEST(FirstVertexFilter, AChannelWithoutThroughputNeitherTakesNorGivesLight) {
    // One sample in three has no red throughput (a cyan albedo): its red stays zero, and it
    // does not pull its neighbours' red average down.
    FilterBench t;
    const Rgb e(2.f, 2.f, 2.f);
    std::vector<Rgb> expected(kW * kH);
    t.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.modulation = ((x + s) % 3 == 0) ? Rgb(0.f, 0.6f, 0.6f) : Rgb(0.6f);
        f.camera = f.modulation * e;
        expected[y * kW + x] += f.camera * (1.f / kSpp);
    });
    t.run();
    for (int i = 0; i < kW * kH; ++i) expectNear(t.img.pixels[i], expected[i], 1e-5f);
}

TEST(FirstVertexFilter, AveragesNoiseAwayOverTheNeighbours) {
    // i.i.d. noise of mean 1 per unit albedo: inside the image (away from its border) the
    // filtered pixels scatter far less than the unfiltered ones, around the same mean. A
    // radius of 2.5 footprints holds about pi 2.5² x 2 = 39 same-parity samples.
    FilterBench t;
    Pcg32 rng = Pcg32::forPath(2, 0, 0);
    std::vector<double> raw(kW * kH, 0);
    t.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.modulation = Rgb(1.f);
        const float v = -std::log(1.f - rng.uniform());  // exponential, mean 1, sd 1
        f.light[s / 2] = Rgb(v);
        raw[y * kW + x] += v / kSpp;
    });
    t.run();
    double sumRaw = 0, sumF = 0, ssRaw = 0, ssF = 0;
    int n = 0;
    for (int y = 3; y < kH - 3; ++y)
        for (int x = 3; x < kW - 3; ++x) {
            const double a = raw[y * kW + x], b = t.img.pixels[y * kW + x].g;
            sumRaw += a, sumF += b, ssRaw += (a - 1) * (a - 1), ssF += (b - 1) * (b - 1);
            ++n;
        }
    EXPECT_NEAR(sumF / n, 1.0, 0.15);
    EXPECT_LT(ssF, 0.25 * ssRaw) << "filtered mean square deviation " << ssF / n << ", raw "
                                 << ssRaw / n;
}

TEST(FirstVertexFilter, MergesASurfacesSamplesIntoOneRecordPerPixelAndParity) {
    // On one plane the four samples of a pixel (two per parity, half a footprint apart) make
    // two records; where each sample of a pixel faces another way they make four. A dropped
    // sample's new record goes again, and the next sample of its pixel starts afresh.
    FilterBench plane;
    plane.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.modulation = Rgb(0.5f);
    });
    EXPECT_EQ(plane.groups.groups(), static_cast<size_t>(2 * kW * kH));
    EXPECT_EQ(plane.groups.bytes(), 2 * kW * kH * sizeof(FilterGroup));

    FilterBench facets;
    facets.fill([&](int x, int y, int s, Sample& f) {
        f.p = onPlaneZ(x, y, s);
        f.n = s < 2 ? Vec3{0, 0, 1} : Vec3{0, 0, -1};
        f.modulation = Rgb(0.5f);
    });
    EXPECT_EQ(facets.groups.groups(), static_cast<size_t>(4 * kW * kH));

    FilterGroups g;
    EXPECT_EQ(g.place(7, 0, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, 0.1f), 0u);
    g.truncate(0, 0);  // the sample was dropped
    EXPECT_EQ(g.groups(), 0u);
    EXPECT_EQ(g.place(7, 0, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, 0.1f), 0u);
    const Rgb light[2] = {Rgb(0.2f), Rgb(0.4f)};
    g.add(0, 0, Rgb(0.5f), Rgb(0.1f), light);
    EXPECT_EQ(g.place(7, 0, {0.05f, 0, 0}, {0, 0, 1}, {0, 0, 1}, 0.1f), 0u);  // joins the first
    EXPECT_EQ(g.place(7, 0, {0.15f, 0, 0}, {0, 0, 1}, {0, 0, 1}, 0.1f), 1u);  // beyond its radius
    EXPECT_EQ(g.place(8, 0, {0.01f, 0, 0}, {0, 0, 1}, {0, 0, 1}, 0.1f), 2u);  // another pixel
    const FilterGroup& first = g.list(0)[0];
    // Demodulated: divided by the modulation.
    EXPECT_FLOAT_EQ(first.camera.g, 0.1f / 0.5f);
    EXPECT_FLOAT_EQ(first.light[0].g, 0.2f / 0.5f);
    EXPECT_FLOAT_EQ(first.light[1].g, 0.4f / 0.5f);
    EXPECT_EQ(first.count, 1);
    EXPECT_EQ(first.valid[0], 1);
    EXPECT_EQ(g.samples(), 1u);
}

TEST(FirstVertexFilter, AGrazingViewStretchesTheKernelAlongTheViewOnly) {
    // A surface seen at cos theta = 1/4: the kernel reaches r / cos theta = 4 r along the
    // view's direction on the surface (here -y) and r across it (x). Three samples, one per
    // pixel of a 3 x 1 image: the centre, one 3 r along the view, one 1.5 r across. The
    // centre and the one along average each other; the one across stays alone. Seen
    // frontally, nobody is anybody's neighbour.
    const float r = 0.01f, c = 0.25f;
    auto run = [&](Vec3 wo) {
        PhaseImage img;
        img.width = 3;
        img.height = 1;
        img.pixels.assign(3, Rgb());
        QuarterSplit quarters(3, 1, 1, 0, {0.0, 0.0});  // inactive: one sample per pixel
        FilterGroups groups;
        const Vec3 at[3] = {{0, 0, 0}, {0, 3 * r, 0}, {1.5f * r, 0, 0}};
        const float light[3] = {1.f, 10.f, 100.f};
        for (uint32_t i = 0; i < 3; ++i) {
            const uint32_t g = groups.place(i, 0, at[i], {0, 0, 1}, wo, r);
            const Rgb none[2] = {Rgb(), Rgb()};
            groups.add(0, g, Rgb(1.f), Rgb(light[i]), none);
        }
        filterFirstVertices(groups, 2.f, 1.f, img, quarters);
        return img.pixels;
    };
    const std::vector<Rgb> grazing = run({0, -std::sqrt(1 - c * c), c});
    EXPECT_FLOAT_EQ(grazing[0].g, 5.5f);
    EXPECT_FLOAT_EQ(grazing[1].g, 5.5f);
    EXPECT_FLOAT_EQ(grazing[2].g, 100.f);
    const std::vector<Rgb> frontal = run({0, 0, 1});
    EXPECT_FLOAT_EQ(frontal[0].g, 1.f);
    EXPECT_FLOAT_EQ(frontal[1].g, 10.f);
    EXPECT_FLOAT_EQ(frontal[2].g, 100.f);
}
