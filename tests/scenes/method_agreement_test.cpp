// pt, pm and cpim against long path-traced references (data/references, made by
// scripts/make_references.sh): short renders must agree within what the error estimates
// of both images allow. Compared on 4 x 4 blocks of the image, so that the comparison has
// power (a block mean has a small standard error) while the photon methods' blur of edges
// averages out inside a block. Photon-method bias: see the radius setting below.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "imphoton/io/exr.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scenefile/scene_file.h"

using namespace imphoton;

namespace {

struct Case {
    const char* scene;
    int width, height;
    int phases;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.scene;
}

struct Block {
    double mean = 0, se = 0;
};

std::vector<Block> blocks(int w, int h, const auto& meanAt, const auto& seAt) {
    std::vector<Block> out(16);
    std::vector<int> n(16, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int b = (y * 4 / h) * 4 + (x * 4 / w);
            const size_t i = static_cast<size_t>(y) * w + x;
            out[b].mean += meanAt(i);
            out[b].se += seAt(i) * seAt(i);
            ++n[b];
        }
    for (int b = 0; b < 16; ++b) {
        out[b].mean /= n[b];
        out[b].se = std::sqrt(out[b].se) / n[b];
    }
    return out;
}

// A test name from a method's name ("cpim-guided" -> "cpim_guided").
std::string testName(std::string n) {
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
}

class MethodAgreement : public ::testing::TestWithParam<std::tuple<Case, const char*>> {};

// Renders `scene` briefly with `method` and compares its 4 x 4 block means with those of
// the reference. A block's standard error: its pixels' own errors summed as if independent,
// times the over-dispersion of the per-phase block means against that, pooled over the
// blocks (never below 1). The photon methods' pixels can be correlated — one light path
// reaches the photons or imphotons of many neighbours — and then the sum alone understates
// their blocks' error (measured: x1.46 for cpim on the street canyon, x1.32 for pm in the
// mirror room); a block's own 12 phase means would give a bound too loose to test.
// "cpim-guided": cpim with its light paths guided (render.guide_light_paths true).
void expectBlocksMatch(const std::string& scenePath, const std::string& refPath, int width,
                       int height, int phases, std::string method) {
    scenefile::SceneFile sf = scenefile::loadSceneFile(scenePath, {});
    sf.scene.camera.width = width;
    sf.scene.camera.height = height;
    auto scene = Scene::build(sf.scene);
    RenderSettings s;
    if (method == "cpim-guided") {
        method = "cpim";
        s.photon.guideLightPaths = LightGuide::On;
    }
    s.method = method;
    s.phases = phases;
    s.samplesPerPhase = 4;
    s.seed = 3;
    // Kernel and boundary bias of the density estimates (and of cpim's filter) grows like r² and is
    // not part of the noise-only error estimate; quarter-footprint radii keep it well below the
    // noise of these short runs (it then falls further as the radii shrink from phase to phase).
    // At half footprints the guided cpim's street-canyon blocks, whose imphotons line the
    // facades' edges, read 0.4 standard errors low on average over 8 seeds (one block 4.3 at
    // one seed); at a quarter 0.0.
    s.photon.radiusFactor = 0.25f;
    s.photon.causticRadiusFactor = 0.25f;
    s.photon.imphotonRadiusFactor = 0.25f;
    s.photon.filterRadiusFactor = 0.25f;  // cpim's path-space filter: the same kind of blur
    // Each phase's block means, from the film's running means after it.
    std::vector<std::array<double, 16>> perPhase;
    std::array<double, 16> last{};
    const RenderResult r =
        render(*scene, s, nullptr, [&](const RenderResult& now, const RenderSettings&) {
            const auto running = blocks(
                width, height, [&](size_t i) { return now.film.meanY(i); },
                [](size_t) { return 0.0; });
            const int p = now.film.phases();
            std::array<double, 16> v{};
            for (int k = 0; k < 16; ++k) {
                v[k] = p * running[k].mean - (p - 1) * last[k];
                last[k] = running[k].mean;
            }
            perPhase.push_back(v);
        });
    EXPECT_EQ(r.droppedSamples, 0u);
    ASSERT_EQ(static_cast<int>(perPhase.size()), phases);
    // Guided where there are imphotons and a light at infinity (the closed rooms have none,
    // the single plane no imphoton map).
    if (s.photon.guideLightPaths == LightGuide::On) {
        const TransportAnalysis& t = scene->transport();
        EXPECT_EQ(r.phases[0].stats.guide, t.lightsAtInfinity && t.indirect);
    }

    const io::ExrLuminance ref = io::readExrLuminance(refPath);
    ASSERT_EQ(ref.width, width);
    ASSERT_EQ(ref.height, height);
    const auto a = blocks(
        width, height, [&](size_t i) { return r.film.meanY(i); },
        [&](size_t i) { return r.film.stdErrY(i); });
    const auto b = blocks(
        width, height, [&](size_t i) { return double{ref.Y[i]}; },
        [&](size_t i) { return double{ref.Ystderr[i]}; });
    double ratioSum = 0;
    int ratios = 0;
    for (int k = 0; k < 16; ++k) {
        if (!(a[k].se > 0)) continue;
        double ss = 0;
        for (const auto& v : perPhase) ss += (v[k] - a[k].mean) * (v[k] - a[k].mean);
        ratioSum += ss / (phases - 1) / phases / (a[k].se * a[k].se);
        ++ratios;
    }
    const double inflation = std::max(1.0, ratios ? ratioSum / ratios : 1.0);
    for (int k = 0; k < 16; ++k) {
        if (b[k].mean <= 0) continue;
        const double se = a[k].se * std::sqrt(inflation);
        const double sigma = std::sqrt(se * se + b[k].se * b[k].se);
        // 4 sigma: two-sided 6.3e-5 if normal; over 16 blocks x 21 cases a false alarm about
        // once in 50 runs of the suite, more where an estimate is heavy-tailed.
        EXPECT_LE(std::fabs(a[k].mean - b[k].mean), 4 * sigma)
            << scenePath << " " << method << " block " << k << ": " << a[k].mean << " +- " << se
            << " (pixels' errors x " << std::sqrt(inflation) << ") vs reference " << b[k].mean
            << " +- " << b[k].se;
    }
}

}  // namespace

TEST_P(MethodAgreement, BlocksMatchThePathTracedReference) {
    const auto [c, method] = GetParam();
    if (std::string(c.scene) == "glass_sphere" && std::string(method) == "pt")
        GTEST_SKIP() << "the path tracer finds the caustic under the glass ball (L S+ D E) only "
                        "when a diffuse bounce happens to hit the 5 cm lamp through the ball: "
                        "a heavy-tailed estimate that a short run under-estimates by about 1 % "
                        "while its own standard error says 0.1 % (the reference, 600 s of pt, "
                        "agrees with pm and cpim here and with its previous 480 s version "
                        "within 0.2 % per block)";
    const std::string data = IMPHOTON_DATA_DIR;
    expectBlocksMatch(data + "/scenes/" + c.scene + ".json",
                      data + "/references/" + c.scene + "_pt.exr", c.width, c.height, c.phases,
                      method);
}

// The head-up display in daylight (data/hud/hud.json, its own 240 x 120 view): the sunlit
// dashboard seen in the windshield comes through the window chains of every method, the
// road's indirect light through cpim's continued paths (its imphotons are starved). pm is not
// held to it: its photons, spread over a kilometre, reach the view as rare heavy blobs.
class HudAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(HudAgreement, BlocksMatchTheHudReference) {
    const std::string data = IMPHOTON_DATA_DIR;
    expectBlocksMatch(data + "/hud/hud.json", data + "/references/hud_pt.exr", 240, 120, 12,
                      GetParam());
}

INSTANTIATE_TEST_SUITE_P(Methods, HudAgreement, ::testing::Values("pt", "cpim", "cpim-guided"),
                         [](const auto& info) { return testName(info.param); });

// A street canyon in sunlight (data/scenes/street_canyon.json, 160 x 120): facades relight
// each other and the street. cpim's imphotons starve here; with guided light paths they get
// light (0.7 hits each) and serve. pm is left out for the HUD's reason.
class StreetCanyonAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(StreetCanyonAgreement, BlocksMatchTheCanyonReference) {
    const std::string data = IMPHOTON_DATA_DIR;
    expectBlocksMatch(data + "/scenes/street_canyon.json",
                      data + "/references/street_canyon_pt.exr", 160, 120, 12, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Methods, StreetCanyonAgreement,
                         ::testing::Values("pt", "cpim", "cpim-guided"),
                         [](const auto& info) { return testName(info.param); });

INSTANTIATE_TEST_SUITE_P(Scenes, MethodAgreement,
                         ::testing::Combine(::testing::Values(Case{"single_plane", 128, 96, 8},
                                                              Case{"cornell", 128, 128, 24},
                                                              Case{"glass_sphere", 128, 96, 24},
                                                              Case{"mirror_room", 128, 96, 16}),
                                            ::testing::Values("pt", "pm", "cpim", "cpim-guided")),
                         [](const auto& info) {
                             return testName(std::string(std::get<0>(info.param).scene) + "_" +
                                             std::get<1>(info.param));
                         });
