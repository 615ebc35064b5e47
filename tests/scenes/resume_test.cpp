// A run resumed from its state file renders the phases an uninterrupted run would: the same
// film bit for bit, with the light-path balance and cpim's starved-imphoton state carried over.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/io/render_state.h"
#include "imphoton/render/renderer.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {

SceneDescription room() {
    return lampRoom(16, 12);
}

// cpim's imphotons are starved here, so its phases depend on the state it carries (probing
// the map again every 16 phases).
SceneDescription openGround() {
    return sunlitWallOverGround();
}

RenderSettings settings(const char* method, int phases) {
    RenderSettings s;
    s.method = method;
    s.phases = phases;
    s.samplesPerPhase = 4;  // >= 2: pm and cpim balance their light paths
    s.seed = 7;
    return s;
}

void expectSameFilm(const Film& a, const Film& b) {
    ASSERT_EQ(a.phases(), b.phases());
    EXPECT_EQ(a.sumRgb(), b.sumRgb());
    EXPECT_EQ(a.meanYs(), b.meanYs());
    EXPECT_EQ(a.m2Ys(), b.m2Ys());
    EXPECT_EQ(a.meanBiases(), b.meanBiases());
    EXPECT_EQ(a.blockMeanBiases(), b.blockMeanBiases());
    EXPECT_EQ(a.blockM2Biases(), b.blockM2Biases());
}

struct Case {
    const char* method;
    SceneDescription (*scene)();
    int first, total;
};

class Resume : public ::testing::TestWithParam<Case> {};

TEST_P(Resume, ResumedRunIsBitIdenticalToAnUninterruptedOne) {
    const Case c = GetParam();
    const auto scene = Scene::build(c.scene());
    const RenderResult whole = render(*scene, settings(c.method, c.total));
    const RenderResult part = render(*scene, settings(c.method, c.first));

    const std::string path = ::testing::TempDir() + "resume_" + c.method + ".state";
    const io::RunIdentity id = io::runIdentity(settings(c.method, 0), part.method, 16, 12, "scene");
    io::writeRenderState(path, part, id);
    const RenderResult back = io::readRenderState(path, id);
    EXPECT_EQ(back.balanceState, part.balanceState);
    EXPECT_EQ(back.integratorState, part.integratorState);

    const RenderResult resumed = render(*scene, settings(c.method, c.total), nullptr, {}, &back);
    EXPECT_EQ(resumed.resumedPhases, c.first);
    ASSERT_EQ(resumed.phases.size(), static_cast<size_t>(c.total));
    expectSameFilm(resumed.film, whole.film);
    for (int k = 0; k < c.total; ++k)
        EXPECT_EQ(resumed.phases[k].stats.lightPaths, whole.phases[k].stats.lightPaths)
            << "phase " << k + 1;
    EXPECT_GE(resumed.totalTimeS, part.totalTimeS);
    std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Methods, Resume,
                         ::testing::Values(Case{"pt", room, 3, 6}, Case{"pm", room, 3, 6},
                                           Case{"cpim", room, 3, 6},
                                           Case{"cpim", openGround, 10, 20}),
                         [](const auto& info) {
                             return std::string(info.param.method) +
                                    (info.param.scene == room ? "Room" : "OpenGround");
                         });

TEST(Resume, StarvedCpimCarriesItsState) {
    // Resumed in the middle of the starved stretch, the probe still falls on phase 17.
    const auto scene = Scene::build(openGround());
    const RenderResult part = render(*scene, settings("cpim", 10));
    ASSERT_EQ(part.integratorState.size(), 1u);
    EXPECT_EQ(part.integratorState[0], 1);  // starved
    EXPECT_EQ(part.blockPlan.carried, part.integratorState);
    const RenderResult resumed = render(*scene, settings("cpim", 20), nullptr, {}, &part);
    EXPECT_TRUE(resumed.phases[16].stats.cameraContinues);
    EXPECT_GT(resumed.phases[16].stats.imphotons, 0u);  // phase 17 probes the map
    EXPECT_EQ(resumed.phases[15].stats.imphotons, 0u);  // phase 16 does not
}

TEST(Resume, AFinishedRunIsNotRenderedFurther) {
    const auto scene = Scene::build(room());
    const RenderResult part = render(*scene, settings("pt", 4));
    const RenderResult again = render(*scene, settings("pt", 4), nullptr, {}, &part);
    EXPECT_EQ(again.phases.size(), 4u);
    EXPECT_EQ(again.stopReason, "phase count reached");
    expectSameFilm(again.film, part.film);
}

TEST(Resume, ARunOfOtherSettingsIsRefusedNamingTheField) {
    const auto scene = Scene::build(room());
    const RenderResult part = render(*scene, settings("pt", 2));
    const std::string path = ::testing::TempDir() + "resume_other.state";
    io::writeRenderState(path, part, io::runIdentity(settings("pt", 0), "pt", 16, 12, "scene"));
    RenderSettings other = settings("pt", 0);
    other.seed = 8;
    try {
        io::readRenderState(path, io::runIdentity(other, "pt", 16, 12, "scene"));
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      ": the saved run differs from this one in its seed (7 there, 8 here); "
                      "resume only the run that wrote it");
    }
    try {
        io::readRenderState(path, io::runIdentity(settings("pt", 0), "pt", 16, 12, "changed"));
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("differs from this one in its scene digest"),
                  std::string::npos)
            << e.what();
    }
    // A method other than the saved one is refused by the renderer too.
    EXPECT_THROW(render(*scene, settings("cpim", 4), nullptr, {}, &part), InputError);
    std::filesystem::remove(path);
}

TEST(Resume, DamagedStateFilesAreClearErrors) {
    const std::string path = ::testing::TempDir() + "resume_damaged.state";
    std::ofstream(path) << "hello";
    const io::RunIdentity id = io::runIdentity(settings("pt", 0), "pt", 16, 12, "scene");
    try {
        io::readRenderState(path, id);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": not an imphoton state file");
    }
    const auto scene = Scene::build(room());
    io::writeRenderState(path, render(*scene, settings("pt", 2)), id);
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size - 100);
    try {
        io::readRenderState(path, id);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": the state file is truncated");
    }
    std::filesystem::remove(path);
}

}  // namespace
