// The photon methods' variance split on a real scene (the glass sphere: caustics and
// indirect light): the quarter images average to the phase image, and the components read off
// them add up to the phase-to-phase variance the film measures — the balance of light paths
// rests on both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "imphoton/core/student_t.h"
#include "imphoton/render/light_path_balance.h"
#include "imphoton/render/method_registry.h"
#include "imphoton/scenefile/scene_file.h"

using namespace imphoton;

namespace {

std::unique_ptr<Scene> glassSphere() {
    scenefile::SceneFile sf =
        scenefile::loadSceneFile(std::string(IMPHOTON_DATA_DIR) + "/scenes/glass_sphere.json", {});
    sf.scene.camera.width = 64;
    sf.scene.camera.height = 48;
    return Scene::build(sf.scene);
}

PhaseContext context(uint32_t phase, uint64_t lightPaths) {
    PhaseContext ctx;
    ctx.seed = 5;
    ctx.phase = phase;
    ctx.samplesPerPixel = 4;
    ctx.photon.lightPathsPerPhase = lightPaths;
    return ctx;
}

class VarianceSplit : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(VarianceSplit, QuartersAverageToThePhaseImage) {
    auto scene = glassSphere();
    auto method = makeIntegrator(GetParam());
    PhaseImage img;
    // 16 chunks of 512 paths: both halves hold 4096 light paths, both 2 samples per pixel.
    method->runPhase(*scene, context(0, 8192), img);
    ASSERT_EQ(img.quarters.size(), 4 * img.pixels.size());
    double maxRel = 0;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        const double y = img.pixels[i].luminance();
        const double q = (double{img.quarters[4 * i]} + img.quarters[4 * i + 1] +
                          img.quarters[4 * i + 2] + img.quarters[4 * i + 3]) /
                         4;
        maxRel = std::max(maxRel, std::fabs(q - y) / std::max(y, 1e-3));
    }
    EXPECT_LT(maxRel, 1e-4);
    // One sample per pixel cannot be split: no quarters.
    PhaseContext one = context(1, 8192);
    one.samplesPerPixel = 1;
    method->runPhase(*scene, one, img);
    EXPECT_TRUE(img.quarters.empty());
}

TEST_P(VarianceSplit, ComponentsAddUpToTheMeasuredVariance) {
    auto scene = glassSphere();
    const Camera& cam = scene->camera();
    const uint64_t nE = static_cast<uint64_t>(cam.width()) * cam.height() * 4;
    auto method = makeIntegrator(GetParam());
    for (const uint64_t nL : {nE / 4, nE}) {
        // The per-phase relative variance the model predicts, A + B / N_L, averaged over the
        // phases (the film's spread includes the early, noisier estimates of the balance too).
        Film f(cam.width(), cam.height(), cam.viewMask());
        LightPathBalance balance(nE);
        double predicted = 0;
        const int phases = 48;
        for (int k = 0; k < phases; ++k) {
            PhaseImage img;
            PhaseStats st = method->runPhase(*scene, context(static_cast<uint32_t>(k), nL), img);
            f.addPhase(img);
            balance.update(img, st, f);
            if (k >= phases / 2)
                predicted += balance.cameraVariance() / static_cast<double>(nE) +
                             balance.lightVariance() / static_cast<double>(nL);
        }
        predicted /= phases - phases / 2;
        // Measured: the film's relative standard error, squared, times the phase count (its
        // error bar less Student's widening for 48 phases, 1.022).
        const double measured = std::pow(f.relativeError() / errorBarFactor(phases), 2) * phases;
        EXPECT_NEAR(predicted, measured, 0.1 * measured) << "N_L = " << nL;
    }
}

INSTANTIATE_TEST_SUITE_P(PhotonMethods, VarianceSplit, ::testing::Values("pm", "cpim"),
                         [](const auto& info) { return std::string(info.param); });
