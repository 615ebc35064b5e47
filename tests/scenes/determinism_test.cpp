// Same seed, same image — whatever the number of threads.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/error.h"
#include "imphoton/render/renderer.h"
#include "support/scenes.h"

using namespace imphoton;
using namespace imphoton::test;

namespace {
SceneDescription box() {
    return lampRoom(20, 16);
}
RenderResult run(const Scene& s, int threads, uint64_t seed, const char* method = "pt") {
    RenderSettings st;
    st.method = method;
    st.phases = 3;
    st.samplesPerPhase = 2;
    st.threads = threads;
    st.seed = seed;
    return render(s, st);
}
}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalImages) {
    auto scene = Scene::build(box());
    const RenderResult a = run(*scene, 1, 5), b = run(*scene, 2, 5), c = run(*scene, 2, 6);
    size_t differ = 0, lit = 0;
    for (size_t i = 0; i < 20 * 16; ++i) {
        const Rgb x = a.film.mean(i), y = b.film.mean(i);
        EXPECT_EQ(x.r, y.r);
        EXPECT_EQ(x.g, y.g);
        EXPECT_EQ(x.b, y.b);
        EXPECT_EQ(a.film.stdErrY(i), b.film.stdErrY(i));
        if (a.film.meanY(i) > 0) ++lit;
        if (a.film.meanY(i) != c.film.meanY(i)) ++differ;
    }
    // A different seed is a different estimate.
    EXPECT_GT(lit, 100u);
    EXPECT_GE(differ, lit * 9 / 10);
    EXPECT_EQ(a.phases.back().stats.rays, b.phases.back().stats.rays);
}

class PhotonDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(PhotonDeterminism, PhotonMethodsAreBitIdenticalWithOneAndTwoThreads) {
    // The maps are built and the imphoton splats summed in a fixed order of path blocks.
    auto scene = Scene::build(box());
    const RenderResult a = run(*scene, 1, 5, GetParam()), b = run(*scene, 2, 5, GetParam());
    for (size_t i = 0; i < 20 * 16; ++i) {
        EXPECT_EQ(a.film.meanY(i), b.film.meanY(i)) << "pixel " << i;
        EXPECT_EQ(a.film.stdErrY(i), b.film.stdErrY(i)) << "pixel " << i;
    }
    EXPECT_EQ(a.phases.back().stats.photons + a.phases.back().stats.imphotons,
              b.phases.back().stats.photons + b.phases.back().stats.imphotons);
    EXPECT_GT(a.phases.back().stats.photons + a.phases.back().stats.imphotons +
                  a.phases.back().stats.causticPhotons,
              0u);
}

INSTANTIATE_TEST_SUITE_P(Methods, PhotonDeterminism, ::testing::Values("pm", "cpim"));

class PhaseSplit : public ::testing::TestWithParam<const char*> {};

// Two cooperating processes (phase offsets 0 and 1, stride 2) render the phases of one run
// with twice as many; merged, their films are that run's film up to rounding — the
// property the VTK renderer's MPI split relies on. With a fixed number of light paths: in
// the photon methods' auto mode each process balances its own phases, so its counts (and
// the merged image, still an average of unbiased phases) depend on how the phases were
// split.
TEST_P(PhaseSplit, MergedHalvesEqualOneRunWithTwiceThePhases) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = GetParam();
    s.photon.lightPathsPerPhase = 20 * 16 * 2;
    s.samplesPerPhase = 2;
    s.seed = 9;
    s.phases = 4;
    const RenderResult whole = render(*scene, s);
    s.phases = 2;
    s.phaseStride = 2;
    s.phaseOffset = 0;
    RenderResult even = render(*scene, s);
    s.phaseOffset = 1;
    const RenderResult odd = render(*scene, s);
    // The halves are different estimates...
    size_t differ = 0, lit = 0;
    for (size_t i = 0; i < 20 * 16; ++i) {
        lit += whole.film.meanY(i) > 0;
        differ += even.film.meanY(i) != odd.film.meanY(i);
    }
    EXPECT_GT(lit, 100u);
    EXPECT_GE(differ, lit * 9 / 10);
    // ... and together they are the whole.
    even.film.merge(odd.film);
    ASSERT_EQ(even.film.phases(), 4);
    for (size_t i = 0; i < 20 * 16; ++i) {
        const double y = whole.film.meanY(i);
        EXPECT_NEAR(even.film.meanY(i), y, 1e-9 * (1 + y)) << "pixel " << i;
        EXPECT_NEAR(even.film.mean(i).r, whole.film.mean(i).r, 1e-5 * (1 + y)) << "pixel " << i;
        const double se = whole.film.stdErrY(i);
        EXPECT_NEAR(even.film.stdErrY(i), se, 1e-7 * (1 + se)) << "pixel " << i;
    }
    EXPECT_NEAR(even.film.relativeError(), whole.film.relativeError(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Methods, PhaseSplit, ::testing::Values("pt", "cpim"));

TEST(Renderer, RejectsAPhaseOffsetOutsideTheStride) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.phases = 1;
    s.phaseStride = 2;
    s.phaseOffset = 2;
    try {
        render(*scene, s);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "render: phase offset 2 must be below the phase stride 2");
    }
}

TEST(Renderer, StopsOnPhasesSppAndTargetError) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = "pt";
    s.spp = 10;
    s.samplesPerPhase = 4;
    RenderResult r = render(*scene, s);
    EXPECT_EQ(r.phases.size(), 3u);
    EXPECT_EQ(r.stopReason, "samples per pixel reached");
    s.spp = 0;
    s.targetError = 0.2;
    s.minPhases = 4;
    r = render(*scene, s);
    EXPECT_LE(r.phases.back().estimatedError, 0.2);
    EXPECT_GE(r.phases.size(), 4u);
    EXPECT_EQ(r.stopReason, "target error reached");
    // The error estimate falls as phases accumulate (roughly as 1/sqrt(P)).
    EXPECT_LT(r.phases.back().estimatedError, r.phases[1].estimatedError);
}

TEST(Renderer, InterruptStopsAfterThePhase) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = "pt";
    s.phases = 100;
    InterruptFlags flags;
    const RenderResult r =
        render(*scene, s, &flags, [&](const RenderResult& rr, const RenderSettings&) {
            if (rr.phases.size() == 2) flags.stop = true;
        });
    EXPECT_EQ(r.phases.size(), 2u);
    EXPECT_EQ(r.film.phases(), 2);
    EXPECT_EQ(r.stopReason, "interrupted");
}

TEST(Renderer, UnknownMethodIsAnError) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = "magic";
    try {
        render(*scene, s);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "render.method: unknown method 'magic' (expected auto, pt, pm or cpim)");
    }
}

TEST(SceneBuild, DegenerateTrianglesAreDroppedWithACount) {
    SceneDescription d = box();
    ObjectDesc o;
    o.name = "scene.json: objects[4] (bad.obj)";
    o.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    o.mesh.triangles = {{0, 1, 2}, {0, 1, 3}, {2, 2, 1}};  // two of zero area
    d.objects.push_back(o);
    SceneBuildReport rep;
    auto scene = Scene::build(d, &rep);
    EXPECT_EQ(rep.degenerateTrianglesDropped, 2u);
    ASSERT_EQ(rep.warnings.size(), 1u);
    EXPECT_EQ(rep.warnings[0],
              "scene.json: objects[4] (bad.obj): dropped 2 degenerate triangle(s) (zero area)");
}

TEST(SceneBuild, NonFiniteVertexIsAnErrorNamingTheObject) {
    SceneDescription d = box();
    ObjectDesc o;
    o.name = "scene.json: objects[4]";
    o.mesh.positions = {{0, 0, 0}, {1, std::nan(""), 0}, {0, 1, 0}};
    o.mesh.triangles = {{0, 1, 2}};
    d.objects.push_back(o);
    try {
        Scene::build(d);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "scene.json: objects[4]: vertex 1 is not finite (NaN or Inf)");
    }
}

TEST(SceneBuild, NoLightRendersBlackWithoutNaN) {
    SceneDescription d = box();
    d.objects.erase(d.objects.begin() + 2);  // the lamp
    SceneBuildReport rep;
    auto scene = Scene::build(d, &rep);
    EXPECT_EQ(rep.warnings.back(), "the scene has no light: the image will be black");
    RenderSettings s;
    s.method = "pt";
    s.phases = 2;
    const RenderResult r = render(*scene, s);
    EXPECT_EQ(r.droppedSamples, 0u);
    for (size_t i = 0; i < 20 * 16; ++i) EXPECT_EQ(r.film.meanY(i), 0.0);
}

TEST(Renderer, WarnsWhenTheEstimatedErrorRisesLate) {
    // A well-behaved run: the error falls as 1/sqrt(phases). No warning.
    std::vector<PhaseRecord> phases;
    for (int p = 1; p <= 40; ++p) {
        PhaseRecord r;
        r.phase = p;
        r.noiseError = p < 2 ? std::numeric_limits<double>::infinity() : 0.2 / std::sqrt(p);
        r.estimatedError = r.noiseError;
        phases.push_back(r);
    }
    EXPECT_EQ(errorRiseWarning(phases), "");
    // A bias part resolved late (a photon method's) raises the estimated error, but it is no
    // heavy tail: still no warning.
    for (int p = 30; p <= 40; ++p) {
        phases[p - 1].biasError = 0.1;
        phases[p - 1].estimatedError = std::hypot(phases[p - 1].noiseError, 0.1);
    }
    EXPECT_EQ(errorRiseWarning(phases), "");
    // Bright rare paths at phase 30: the noise jumps to twice its lowest (at phase 29).
    for (int p = 30; p <= 40; ++p) phases[p - 1].noiseError = 2 * 0.2 / std::sqrt(29);
    EXPECT_EQ(errorRiseWarning(phases),
              "the estimated error rose from 3.71 % (phase 29) to 7.43 % (phase 40): rare, very "
              "bright paths arrived late, so the estimate is heavy-tailed and a shorter run would "
              "have under-reported its error");
    // Before phase 8 the estimate is too young to count.
    phases.resize(7);
    EXPECT_EQ(errorRiseWarning(phases), "");
}

TEST(Renderer, AFixedLightPathCountWhoseMapsCannotFitIsRefusedBeforeThePhase) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = "pm";
    s.phases = 1;
    s.photon.lightPathsPerPhase = 1000000;
    s.mapMemoryBytes = 1e6;
    try {
        render(*scene, s);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "render.light_paths_per_phase: 1000000 light paths would need about 0.032 GB "
                     "for a phase's photon maps (32 bytes per light path, about one photon record "
                     "each), more than the 0.001 GB they may use (80 % of this machine's memory "
                     "less the image's); at most 31250 fit");
    }
}

TEST(Renderer, BalancedLightPathsAreHeldToWhatTheMapsMemoryAllows) {
    auto scene = Scene::build(box());
    RenderSettings s;
    s.method = "pm";
    s.phases = 4;
    s.samplesPerPhase = 2;  // N_E = 640, so an unbounded first phase takes 640 light paths
    s.mapMemoryBytes = 8000;
    const RenderResult r = render(*scene, s);
    ASSERT_EQ(r.phases.size(), 4u);
    EXPECT_EQ(r.phases[0].stats.lightPaths, 250u);  // 8000 B / 32 B before anything is measured
    // Later phases: at most as many as fit at the bytes per light path the phase before measured.
    for (size_t k = 1; k < r.phases.size(); ++k) {
        const PhaseStats& before = r.phases[k - 1].stats;
        const double perPath = static_cast<double>(before.mapBytes) / before.lightPaths;
        EXPECT_LE(r.phases[k].stats.lightPaths, static_cast<uint64_t>(std::floor(8000 / perPath)))
            << "phase " << k + 1;
    }
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.back().find("light paths per phase were held at"), std::string::npos)
        << r.warnings.back();
}

class MapGrowth : public ::testing::TestWithParam<const char*> {};

TEST_P(MapGrowth, ALightPassOutgrowingTheMapsMemoryStopsWithTheNumbers) {
    // The estimate before the phase (one 32-byte record per light path: 32 kB) fits in 40 kB,
    // but in a closed room of reflectance 0.9 a light path leaves about ten records: the light
    // pass stops and refuses.
    SceneDescription d = box();
    d.materials.push_back(Material::diffuse(Rgb(0.9f)));
    d.objects.push_back(sphere({0.5, 0.5, 0.5}, 3, 4, "room"));
    auto scene = Scene::build(d);
    RenderSettings s;
    s.method = GetParam();
    s.phases = 1;
    s.photon.lightPathsPerPhase = 1000;
    s.mapMemoryBytes = 40000;
    try {
        render(*scene, s);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind(std::string(GetParam()) + ": the photon records of phase 1 passed ", 0),
                  0u)
            << m;
        EXPECT_NE(m.find("more than the 4e-05 GB the maps may use, after "), std::string::npos)
            << m;
        EXPECT_NE(m.find(" of its 1000 light paths ("), std::string::npos) << m;
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, MapGrowth, ::testing::Values("pm", "cpim"));
