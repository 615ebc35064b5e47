// `imphoton render --resume STATE`: a run stopped after some phases and resumed to more gives
// the image of one uninterrupted run, bit for bit; a state of another run is refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "imphoton/io/exr.h"
#include "support/cli_under_test.h"

using namespace imphoton;
namespace fs = std::filesystem;

namespace {

int renderCornell(const std::string& method, int phases, const fs::path& out,
                  const std::string& extra, int seed = 3) {
    const std::string cmd = test::cliUnderTest() + " render " + IMPHOTON_DATA_DIR +
                            "/scenes/cornell.json --width 24 --height 16 --samples-per-phase 2 "
                            "--checkpoint 0 --quiet --method " +
                            method + " --seed " + std::to_string(seed) + " --phases " +
                            std::to_string(phases) + " -o " + out.string() + " " + extra +
                            " > /dev/null 2> " + out.string() + ".err";
    return std::system(cmd.c_str());
}

std::string readText(const fs::path& p) {
    std::ifstream f(p);
    return {std::istreambuf_iterator<char>(f), {}};
}

class ResumeCli : public ::testing::TestWithParam<const char*> {};

TEST_P(ResumeCli, StoppedAndResumedEqualsUninterrupted) {
    const std::string m = GetParam();
    const fs::path dir = fs::temp_directory_path() / ("imphoton_resume_" + m);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path state = dir / "run.state";
    ASSERT_EQ(renderCornell(m, 12, dir / "whole.exr", ""), 0);
    ASSERT_EQ(renderCornell(m, 5, dir / "part.exr", "--resume " + state.string()), 0);
    ASSERT_TRUE(fs::exists(state));
    ASSERT_EQ(renderCornell(m, 12, dir / "resumed.exr", "--resume " + state.string()), 0);
    const io::ExrLuminance a = io::readExrLuminance((dir / "whole.exr").string());
    const io::ExrLuminance b = io::readExrLuminance((dir / "resumed.exr").string());
    ASSERT_EQ(a.Y.size(), b.Y.size());
    EXPECT_EQ(a.Y, b.Y);
    EXPECT_EQ(a.Ystderr, b.Ystderr);
    // A different seed is another run: refused, naming the field.
    EXPECT_NE(renderCornell(m, 14, dir / "other.exr", "--resume " + state.string(), 4), 0);
    EXPECT_NE(
        readText(dir / "other.exr.err").find("differs from this one in its seed (3 there, 4 here)"),
        std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Methods, ResumeCli, ::testing::Values("pt", "cpim"));

}  // namespace
