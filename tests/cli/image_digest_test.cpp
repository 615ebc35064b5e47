// Bit-identical images across refactorings: `imphoton render` of a fixed list of scenes, each
// with a fixed method, size, phase count and seed, hashed over the bits of every pixel's R, G,
// B, Y and Y.stderr, against the digests recorded in tests/baselines/image_digests.tsv.
//
// The digests were recorded by scripts/image_digests.sh at a named commit (the file's first
// line). A change that is meant to leave images alone must leave every digest as it is; a
// change that is meant to change images re-records them with that script and says so.
// With IMPHOTON_PRINT_DIGESTS=1 every case passes and prints its row with the digest it got;
// IMPHOTON_DIGESTS_FILE names another list.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "imphoton/io/exr.h"
#include "support/cli_under_test.h"

using namespace imphoton;
namespace fs = std::filesystem;

namespace {

struct DigestCase {
    std::string scene;  ///< relative to the source tree's root
    std::string method;
    int width = 0, height = 0, phases = 0, samplesPerPhase = 0;
    uint64_t seed = 0;
    std::string digest;  ///< 16 hex digits
};

std::vector<DigestCase> loadCases() {
    std::vector<DigestCase> cases;
    const char* file = std::getenv("IMPHOTON_DIGESTS_FILE");
    std::ifstream in(file ? file : IMPHOTON_DIGESTS_FILE);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream row(line);
        DigestCase c;
        row >> c.scene >> c.method >> c.width >> c.height >> c.phases >> c.samplesPerPhase >>
            c.seed >> c.digest;
        if (row) cases.push_back(c);
    }
    return cases;
}

// FNV-1a over the bytes of the floats, channel after channel: any bit that moves changes it.
class Fnv1a {
  public:
    void add(const std::vector<float>& v) {
        for (float f : v) {
            uint32_t bits;
            std::memcpy(&bits, &f, sizeof bits);
            for (int k = 0; k < 4; ++k) {
                m_h ^= (bits >> (8 * k)) & 0xffu;
                m_h *= 0x100000001b3ull;
            }
        }
    }
    std::string hex() const {
        char b[17];
        std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(m_h));
        return b;
    }

  private:
    uint64_t m_h = 0xcbf29ce484222325ull;
};

std::string pixelDigest(const io::ExrLuminance& e) {
    std::vector<float> r, g, b;
    for (const Rgb& c : e.rgb) {
        r.push_back(c.r);
        g.push_back(c.g);
        b.push_back(c.b);
    }
    Fnv1a h;
    h.add(r);
    h.add(g);
    h.add(b);
    h.add(e.Y);
    h.add(e.Ystderr);
    return h.hex();
}

std::string caseName(const DigestCase& c) {
    std::string n = c.scene + "_" + c.method;
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

class ImageDigest : public ::testing::TestWithParam<DigestCase> {};

TEST_P(ImageDigest, PixelsAreBitIdenticalToTheRecordedRender) {
    const DigestCase& c = GetParam();
#ifdef IMPHOTON_HAVE_VTK_READERS
    const bool readsMeshes = test::cliReadsMeshes();
#else
    const bool readsMeshes = false;
#endif
    if (!readsMeshes) {
        // A build without the VTK layer reads no mesh files (its scene files say so).
        std::ifstream sceneFile(std::string(IMPHOTON_SOURCE_DIR) + "/" + c.scene);
        const std::string sceneText{std::istreambuf_iterator<char>(sceneFile), {}};
        if (sceneText.find("\"mesh\"") != std::string::npos)
            GTEST_SKIP() << c.scene << " has a mesh file, which needs the VTK readers";
    }
    const fs::path dir = fs::temp_directory_path() / "imphoton_digest";
    fs::create_directories(dir);
    const fs::path out = dir / (caseName(c) + ".exr");
    // No time budget or target error: the phase count alone stops the render.
    const std::string cmd =
        test::cliUnderTest() + " render " + IMPHOTON_SOURCE_DIR + "/" + c.scene + " -o " +
        out.string() + " --method " + c.method + " --width " + std::to_string(c.width) +
        " --height " + std::to_string(c.height) + " --phases " + std::to_string(c.phases) +
        " --samples-per-phase " + std::to_string(c.samplesPerPhase) + " --seed " +
        std::to_string(c.seed) + " --time 0 --target-error 0 --checkpoint 0 --quiet > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const io::ExrLuminance e = io::readExrLuminance(out.string());
    ASSERT_EQ(e.width, c.width);
    ASSERT_EQ(e.height, c.height);
    ASSERT_EQ(e.rgb.size(), e.Y.size());
    ASSERT_EQ(e.Ystderr.size(), e.Y.size());
    const std::string got = pixelDigest(e);
    if (const char* p = std::getenv("IMPHOTON_PRINT_DIGESTS"); p && std::string(p) == "1") {
        std::printf("DIGEST %s %s %d %d %d %d %llu %s\n", c.scene.c_str(), c.method.c_str(),
                    c.width, c.height, c.phases, c.samplesPerPhase,
                    static_cast<unsigned long long>(c.seed), got.c_str());
        return;
    }
    EXPECT_EQ(got, c.digest) << c.scene << " with " << c.method << ": the pixels changed";
}

INSTANTIATE_TEST_SUITE_P(Recorded, ImageDigest, ::testing::ValuesIn(loadCases()),
                         [](const auto& info) { return caseName(info.param); });

}  // namespace
