// The log's errors against a reference image (render/renderer.h, PhaseRecord): with the
// reference's standard errors, reference_relmse_excess takes the reference's own noise out
// of the relMSE, so that it measures the render alone.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "imphoton/core/error.h"
#include "imphoton/core/rng.h"
#include "imphoton/render/renderer.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {
SceneDescription lampOverPlane() {
    SceneDescription d;
    d.camera.position = {0.5, -1.2, 0.6};
    d.camera.lookAt = {0.5, 0.5, 0.0};
    d.camera.width = 32;
    d.camera.height = 32;
    d.materials = {Material::diffuse(Rgb(0.6f)), Material::emitter(Rgb(40.f))};
    // Direct light from an area lamp only: noise without heavy tails.
    d.objects = {rectangle({-1, -1, 0}, {3, 0, 0}, {0, 3, 0}, 0, "floor"),
                 rectangle({0.3, 0.3, 0.9}, {0, 0.3, 0}, {0.3, 0, 0}, 1, "lamp")};
    return d;
}
RenderSettings settings(uint64_t seed, int phases) {
    RenderSettings s;
    s.method = "pt";
    s.phases = phases;
    s.samplesPerPhase = 2;
    s.seed = seed;
    return s;
}
}  // namespace

TEST(ReferenceError, ExcessRelMseTakesTheReferencesOwnNoiseOut) {
    // A reference T (a long run), and a noisy copy R = T + e with known standard errors s:
    // against R, E[relMSE] = relMSE against T + mean s² / (T² + eps²). The excess must come
    // out as the error against T, within what the drawn e allows.
    auto scene = Scene::build(lampOverPlane());
    const RenderResult truth = render(*scene, settings(2, 64));
    const RenderResult img = render(*scene, settings(1, 16));
    const size_t n = truth.film.meanYs().size();
    double meanT = 0, lit = 0;
    for (size_t i = 0; i < n; ++i)
        if (truth.film.meanY(i) > 0) meanT += truth.film.meanY(i), ++lit;
    meanT /= lit;
    const double eps2 = 1e-4 * meanT * meanT;

    auto refY = std::make_shared<std::vector<float>>(n),
         refSe = std::make_shared<std::vector<float>>(n);
    Pcg32 rng = Pcg32::forPath(7, 0, 0);
    double against = 0, var = 0;  // relMSE against T; variance of the excess's estimate
    for (size_t i = 0; i < n; ++i) {
        const double t = truth.film.meanY(i);
        // 10 %: well above the render's own error, and small enough that R's noise barely
        // changes the (R² + eps²) normalisation, which the identity above leaves out.
        const double s = 0.1 * t;
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        const double e = s * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
        (*refY)[i] = static_cast<float>(t > 0 ? std::max(t + e, 1e-6 * t) : 0.0);
        (*refSe)[i] = static_cast<float>(s);
        if (!(t > 0)) continue;
        const double d = img.film.meanY(i) - t, norm = t * t + eps2;
        against += d * d / norm;
        var += (2 * s * s * s * s + 4 * d * d * s * s) / (norm * norm);
    }
    RenderSettings st = settings(1, 16);
    st.referenceY = refY;
    st.referenceStdErr = refSe;
    const PhaseRecord last = render(*scene, st).phases.back();
    against /= lit;
    const double sd = std::sqrt(var) / lit;
    // The noisy reference makes the plain relMSE clearly larger; the excess removes that.
    EXPECT_GT(last.referenceRelMse, against + 8 * sd);
    EXPECT_NEAR(last.referenceRelMseExcess, against, 4 * sd + 0.05 * against);
}

TEST(ReferenceError, NoStandardErrorsNoExcess) {
    auto scene = Scene::build(lampOverPlane());
    const RenderResult ref = render(*scene, settings(2, 2));
    RenderSettings s = settings(1, 2);
    auto refY = std::make_shared<std::vector<float>>();
    for (double y : ref.film.meanYs()) refY->push_back(static_cast<float>(y));
    s.referenceY = refY;
    const RenderResult r = render(*scene, s);
    EXPECT_TRUE(std::isfinite(r.phases.back().referenceRelMse));
    EXPECT_TRUE(std::isnan(r.phases.back().referenceRelMseExcess));
}

TEST(ReferenceError, TheRegionsErrorIsTheMeanOverItsPixelsAlone) {
    // The error over a region is the mean relative error over its pixels with a positive
    // reference: over every pixel it is the whole image's; over the left half, the mean of
    // |I - R| / R there, computed here from the film.
    auto scene = Scene::build(lampOverPlane());
    const RenderResult truth = render(*scene, settings(2, 16));
    const size_t n = truth.film.meanYs().size();
    auto refY = std::make_shared<std::vector<float>>(n);
    for (size_t i = 0; i < n; ++i) (*refY)[i] = static_cast<float>(truth.film.meanY(i));

    RenderSettings st = settings(1, 4);
    st.referenceY = refY;
    st.referenceRegion = std::make_shared<std::vector<uint8_t>>(n, 1);
    const PhaseRecord whole = render(*scene, st).phases.back();
    EXPECT_EQ(whole.referenceRegionError, whole.referenceError);

    auto left = std::make_shared<std::vector<uint8_t>>(n, 0);
    for (size_t i = 0; i < n; ++i) (*left)[i] = i % 32 < 16;
    st.referenceRegion = left;
    const RenderResult r = render(*scene, st);
    double rel = 0;
    int count = 0;
    for (size_t i = 0; i < n; ++i)
        if ((*left)[i] && (*refY)[i] > 0)
            rel += std::fabs(r.film.meanY(i) - (*refY)[i]) / (*refY)[i], ++count;
    ASSERT_GT(count, 0);
    EXPECT_NEAR(r.phases.back().referenceRegionError, rel / count, 1e-12);
    EXPECT_NE(r.phases.back().referenceRegionError, r.phases.back().referenceError);
    // Without a region the records carry none.
    st.referenceRegion.reset();
    EXPECT_TRUE(std::isnan(render(*scene, st).phases.back().referenceRegionError));
}

TEST(ReferenceError, ARegionNeedsAReferenceOfItsSize) {
    auto scene = Scene::build(lampOverPlane());
    RenderSettings st = settings(1, 1);
    st.referenceRegion = std::make_shared<std::vector<uint8_t>>(32 * 32, 1);
    EXPECT_THROW(
        {
            try {
                render(*scene, st);
            } catch (const InputError& e) {
                EXPECT_STREQ(e.what(), "reference region: needs a reference image of its size");
                throw;
            }
        },
        InputError);
}
