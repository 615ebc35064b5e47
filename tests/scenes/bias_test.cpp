// The photon methods' bias estimate (PhaseImage::bias, Film::relativeBias) against the bias
// measured on a case with strong edge bias: the corner of a closed grey box lit by a point
// light, seen from inside, gathered with wide radii, against a path-traced reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "imphoton/render/renderer.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

// A closed 1 m box of reflectance 0.7, a 2 cd point light near the ceiling, and a camera
// looking into the corner where the floor and two walls meet: the gather discs there are cut
// by the edges, so the indirect light (most of the light at this reflectance) is estimated low.
SceneDescription cornerBox(int size) {
    SceneDescription d;
    d.camera.position = {0.75, 0.3, 0.65};
    d.camera.lookAt = {0.0, 1.0, 0.0};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 50;
    d.camera.width = size;
    d.camera.height = size;
    d.materials = {Material::diffuse(Rgb(0.7f))};
    d.objects = {rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, "floor"),
                 rectangle({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0, "ceiling"),
                 rectangle({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, "left"),
                 rectangle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, "right"),
                 rectangle({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 0, "front"),
                 rectangle({0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 0, "back")};
    LightDesc l;
    l.type = LightDesc::Type::Point;
    l.position = {0.6, 0.5, 0.9};
    l.intensity = Rgb(2.f);
    d.lights = {l};
    return d;
}

RenderSettings settings(const char* method, int phases, uint64_t seed) {
    RenderSettings s;
    s.method = method;
    s.phases = phases;
    s.samplesPerPhase = 4;
    s.seed = seed;
    return s;
}

double rawSe2(const Film& f, size_t i) {
    const double p = f.phases();
    return f.m2Ys()[i] / (p * (p - 1));
}

// The bias a render has, measured against an unbiased reference as Film::relativeBias
// estimates it: over the same blocks, relative to the same luminance, the two films' noise
// taken out (their per-pixel variances summed over the block; both runs are long enough that
// this is small beside the bias). Also the signed bias of the image's mean luminance, and the
// noise left in the comparison.
struct MeasuredBias {
    double blockRms = 0, noiseRms = 0, mean = 0, estimatedMean = 0;
};

MeasuredBias measureBias(const Film& f, const Film& ref) {
    const double floor = 0.01 * f.meanImageLuminance();
    const int b = Film::kBiasBlock, w = f.width(), h = f.height();
    double ms = 0, noise = 0, sumD = 0, sumB = 0, sumY = 0, pixels = 0;
    for (int by = 0; by < h; by += b)
        for (int bx = 0; bx < w; bx += b) {
            double d = 0, y = 0, se2 = 0, n = 0;
            for (int yy = by; yy < std::min(h, by + b); ++yy)
                for (int xx = bx; xx < std::min(w, bx + b); ++xx) {
                    const size_t i = static_cast<size_t>(yy) * w + xx;
                    d += f.meanY(i) - ref.meanY(i);
                    se2 += rawSe2(f, i) + rawSe2(ref, i);
                    y += std::max(f.meanY(i), floor);
                    sumB += f.meanBiasY(i);
                    sumY += ref.meanY(i);
                    n += 1;
                }
            sumD += d;
            ms += n * (d * d - se2) / (y * y);
            noise += n * se2 / (y * y);
            pixels += n;
        }
    return {std::sqrt(std::max(0.0, ms / pixels)), std::sqrt(noise / pixels), sumD / sumY,
            sumB / sumY};
}

struct Case {
    const char* method;
    float radiusFactor, imphotonRadiusFactor;
};

class BiasEstimate : public ::testing::TestWithParam<Case> {};

}  // namespace

// The photon estimates near the box's edges miss the part of their disc beyond the edge: the
// image is several per cent low there. The bias part of the estimated error must be within a
// factor 2 of that, and so must the estimate of the image mean's bias.
TEST_P(BiasEstimate, BiasPartIsWithinAFactorTwoOfTheMeasuredEdgeBias) {
    const Case c = GetParam();
    const auto scene = Scene::build(cornerBox(48));
    static const RenderResult ref = render(*scene, settings("pt", 384, 99));  // for both cases
    RenderSettings s = settings(c.method, 64, 1);
    s.photon.radiusFactor = s.photon.causticRadiusFactor = c.radiusFactor;
    s.photon.imphotonRadiusFactor = c.imphotonRadiusFactor;
    const RenderResult r = render(*scene, s);
    ASSERT_TRUE(r.film.hasBias());
    EXPECT_FALSE(ref.film.hasBias());
    EXPECT_EQ(ref.phases.back().biasError, 0.0);

    const MeasuredBias m = measureBias(r.film, ref.film);
    // The case is one of bias: it stands well above the noise left in the comparison (over
    // 144 blocks that measures it to within about 10 %).
    ASSERT_GT(m.blockRms, 2 * m.noiseRms);
    ASSERT_LT(m.mean, -0.01);

    const PhaseRecord& last = r.phases.back();
    EXPECT_EQ(last.biasError, r.film.relativeBias());
    EXPECT_EQ(last.noiseError, r.film.relativeError());
    EXPECT_DOUBLE_EQ(last.estimatedError, std::hypot(last.noiseError, last.biasError));
    EXPECT_GT(last.biasError, 0.5 * m.blockRms);
    EXPECT_LT(last.biasError, 2.0 * m.blockRms);
    EXPECT_GT(m.estimatedMean / m.mean, 0.5) << m.estimatedMean << " vs " << m.mean;
    EXPECT_LT(m.estimatedMean / m.mean, 2.0) << m.estimatedMean << " vs " << m.mean;
    std::printf(
        "%s: block RMS bias measured %.4f (noise %.4f), estimated %.4f; mean measured "
        "%.4f, estimated %.4f\n",
        c.method, m.blockRms, m.noiseRms, last.biasError, m.mean, m.estimatedMean);
}

// pm gathers at the first vertex with 6 pixel footprints; cpim's imphotons are 3 footprints
// and its first-vertex filter the default 3, with no caustic light in the box.
INSTANTIATE_TEST_SUITE_P(EdgeBias, BiasEstimate,
                         ::testing::Values(Case{"pm", 6, 1}, Case{"cpim", 2, 3}),
                         [](const auto& info) { return std::string(info.param.method); });
