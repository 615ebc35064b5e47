// `mpirun -np N imphoton render`: the ranks share the phases, rank 0 adds them in phase order,
// so the image equals one process's bit for bit — with the photon methods' light paths
// balanced and cpim's carried state, whatever N, and when a limit stops the run within a round.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "imphoton/io/exr.h"

using namespace imphoton;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream f(p);
    return {std::istreambuf_iterator<char>(f), {}};
}

/// Renders the Cornell box with `ranks` processes (1: without mpirun); returns the exit status.
int render(int ranks, const std::string& args, const fs::path& out) {
    // As the other tests under mpirun (tests/CMakeLists.txt): CI runs as root in a container.
    for (const char* kv :
         {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1", "OMPI_MCA_plm=isolated",
          "OMPI_MCA_btl_vader_single_copy_mechanism=none"}) {
        const std::string s(kv);
        const size_t eq = s.find('=');
        setenv(s.substr(0, eq).c_str(), s.substr(eq + 1).c_str(), 0);
    }
    const std::string launcher = ranks > 1 ? std::string(IMPHOTON_MPIRUN) + " -np " +
                                                 std::to_string(ranks) + " --oversubscribe "
                                           : std::string();
    const std::string cmd = launcher + IMPHOTON_CLI + " render " + IMPHOTON_DATA_DIR +
                            "/scenes/cornell.json --width 24 --height 16 --samples-per-phase 2 "
                            "--threads 1 --checkpoint 0 --quiet -o " +
                            out.string() + " " + args + " > " + out.string() + ".out 2>&1";
    return std::system(cmd.c_str());
}

void expectSameImage(const fs::path& a, const fs::path& b) {
    const io::ExrLuminance x = io::readExrLuminance(a.string());
    const io::ExrLuminance y = io::readExrLuminance(b.string());
    ASSERT_EQ(x.Y.size(), y.Y.size());
    EXPECT_EQ(x.Y, y.Y);
    EXPECT_EQ(x.Ystderr, y.Ystderr);
    EXPECT_EQ(x.Ybias, y.Ybias);
    ASSERT_EQ(x.rgb.size(), y.rgb.size());
    for (size_t i = 0; i < x.rgb.size(); ++i)
        ASSERT_TRUE(x.rgb[i].r == y.rgb[i].r && x.rgb[i].g == y.rgb[i].g &&
                    x.rgb[i].b == y.rgb[i].b)
            << "pixel " << i;
}

class MpiRender : public ::testing::TestWithParam<const char*> {};

TEST_P(MpiRender, RanksGiveTheImageOfOneProcess) {
    const std::string m = GetParam();
    const fs::path dir = fs::temp_directory_path() / ("imphoton_mpi_render_" + m);
    fs::remove_all(dir);
    fs::create_directories(dir);
    // 11 phases: the plan blocks 0, 1, 2-3, 4-7 and part of 8-15 (renderer.h planBlockEnd).
    const std::string args = "--method " + m + " --phases 11 --seed 5";
    ASSERT_EQ(render(1, args, dir / "one.exr"), 0) << readText(dir / "one.exr.out");
    for (int ranks : {2, 3}) {
        const fs::path out = dir / ("ranks" + std::to_string(ranks) + ".exr");
        ASSERT_EQ(render(ranks, args, out), 0) << readText(out.string() + ".out");
        SCOPED_TRACE(std::to_string(ranks) + " ranks");
        expectSameImage(dir / "one.exr", out);
        EXPECT_NE(readText(out.string() + ".out").find("11 phases, 22 spp"), std::string::npos)
            << readText(out.string() + ".out");
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, MpiRender, ::testing::Values("pt", "pm", "cpim"));

TEST(MpiRender, ATargetReachedWithinARoundStopsWhereOneProcessStops) {
    // Three ranks render phases three at a time; the target error is met at some phase of a
    // round: the run ends there, the round's later phases are dropped.
    const fs::path dir = fs::temp_directory_path() / "imphoton_mpi_render_target";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string args = "--method pt --target-error 0.2 --seed 5";
    ASSERT_EQ(render(1, args, dir / "one.exr"), 0);
    ASSERT_EQ(render(3, args, dir / "three.exr"), 0);
    expectSameImage(dir / "one.exr", dir / "three.exr");
    // The same phases, and a count that is not a multiple of 3 (else the test shows little).
    const std::string one = readText(dir / "one.exr.out"), three = readText(dir / "three.exr.out");
    EXPECT_NE(three.find("(target error reached)"), std::string::npos) << three;
    const auto phases = [](const std::string& t) {
        const size_t at = t.find(" phases, ");
        const size_t from = t.rfind(": ", at);
        return at == std::string::npos || from == std::string::npos
                   ? -1
                   : std::stoi(t.substr(from + 2, at - from - 2));
    };
    EXPECT_EQ(phases(three), phases(one)) << three;
    EXPECT_NE(phases(one) % 3, 0) << one;
}

TEST(MpiRender, ARunResumedUnderTwoRanksGoesOnAsOneProcess) {
    // 5 phases on one process (in the middle of the plan block 4-7), resumed to 11 under two
    // ranks: the image of 11 phases on one process.
    const fs::path dir = fs::temp_directory_path() / "imphoton_mpi_render_resume";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string state = (dir / "run.state").string();
    ASSERT_EQ(render(1, "--method cpim --phases 11 --seed 4", dir / "one.exr"), 0);
    ASSERT_EQ(render(1, "--method cpim --phases 5 --seed 4 --resume " + state, dir / "part.exr"),
              0);
    ASSERT_EQ(render(2, "--method cpim --phases 11 --seed 4 --resume " + state, dir / "two.exr"), 0)
        << readText(dir / "two.exr.out");
    expectSameImage(dir / "one.exr", dir / "two.exr");
    EXPECT_NE(readText(dir / "two.exr.out").find("11 phases (5 resumed)"), std::string::npos)
        << readText(dir / "two.exr.out");
}

}  // namespace
