// EXR output: channels, units and header attributes survive a round trip.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/io/exr.h"
#include "imphoton/scene/scene.h"

using namespace imphoton;

TEST(Exr, FilmRoundTripKeepsLuminanceErrorAndHeader) {
    Film f(3, 2, {});
    for (float v : {1.f, 3.f}) {
        PhaseImage p{3, 2, std::vector<Rgb>(6, Rgb(v, 2 * v, 1.6e9f)), {}, {}};
        f.addPhase(p);
    }
    io::ExrAttributes a;
    a.strings["imphoton:units"] = "cd/m^2";
    a.numbers["imphoton:fov_deg"] = 180;
    const std::string path =
        (std::filesystem::temp_directory_path() / "imphoton_exr_test.exr").string();
    io::writeFilmExr(path, f, a);
    const io::ExrLuminance e = io::readExrLuminance(path);
    ASSERT_EQ(e.width, 3);
    ASSERT_EQ(e.height, 2);
    const Rgb mean(2.f, 4.f, 1.6e9f);
    EXPECT_FLOAT_EQ(e.Y[4], mean.luminance());  // far beyond half-float range: stored as float
    EXPECT_FLOAT_EQ(e.rgb[4].g, 4.f);
    ASSERT_EQ(e.Ystderr.size(), 6u);
    EXPECT_NEAR(e.Ystderr[0], f.stdErrY(0), 1e-3 * f.stdErrY(0));
    EXPECT_EQ(e.attrs.strings.at("imphoton:units"), "cd/m^2");
    EXPECT_EQ(e.attrs.numbers.at("imphoton:fov_deg"), 180);
    std::filesystem::remove(path);
}

TEST(Exr, NotAnExrGivesAClearError) {
    const std::string path = (std::filesystem::temp_directory_path() / "imphoton_not.exr").string();
    std::ofstream(path) << "hello";
    try {
        io::readExrLuminance(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": not a readable OpenEXR file", 0), 0u)
            << e.what();
    }
    std::filesystem::remove(path);
}

TEST(Exr, NoLuminanceChannelIsAClearError) {
    // An EXR with only a depth channel: there is no Y, and no R, G, B to compute it from.
    const std::string path =
        (std::filesystem::temp_directory_path() / "imphoton_depth_only.exr").string();
    {
        std::vector<float> z(16, 1.f);
        Imf::Header h(4, 4);
        h.channels().insert("Z", Imf::Channel(Imf::FLOAT));
        Imf::FrameBuffer fb;
        fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float),
                                  4 * sizeof(float)));
        Imf::OutputFile f(path.c_str(), h);
        f.setFrameBuffer(fb);
        f.writePixels(4);
    }
    try {
        io::readExrLuminance(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ": has no Y channel (nor R, G, B to compute it from)");
    }
    std::filesystem::remove(path);
}

TEST(Exr, ReadingFromMemoryGivesWhatTheFileGives) {
    Film f(4, 3, {});
    PhaseImage p{4, 3, std::vector<Rgb>(12, Rgb(1.f, 2.f, 3.f)), {}, {}};
    f.addPhase(p);
    const std::string path =
        (std::filesystem::temp_directory_path() / "imphoton_exr_memory_test.exr").string();
    io::writeFilmExr(path, f, {});
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const io::ExrLuminance a = io::readExrLuminance(path),
                           b = io::readExrLuminanceFromMemory(bytes, "bytes");
    EXPECT_EQ(a.Y, b.Y);
    EXPECT_EQ(b.width, 4);
    // A truncated file is an error naming the source, not a crash.
    try {
        io::readExrLuminanceFromMemory(bytes.substr(0, bytes.size() / 2), "half.exr");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("half.exr: not a readable OpenEXR file", 0), 0u)
            << e.what();
    }
    std::filesystem::remove(path);
}

TEST(Exr, APhotonMethodsFilmWritesItsBiasAndTheLogsParts) {
    // Two phases with bias estimates {0.1, -0.3} in pixel 5: Y.bias holds their mean; a film
    // without them writes no such channel.
    Film f(4, 3, {});
    for (float b : {0.1f, -0.3f}) {
        PhaseImage p{4, 3, std::vector<Rgb>(12, Rgb(1.f)), {}, std::vector<float>(12, 0.f)};
        p.bias[5] = b;
        f.addPhase(p);
    }
    RenderResult r;
    PhaseRecord rec;
    rec.phase = 2;
    rec.noiseError = 0.03;
    rec.biasError = 0.04;
    rec.estimatedError = 0.05;
    r.phases = {rec};
    const std::string path =
        (std::filesystem::temp_directory_path() / "imphoton_exr_bias_test.exr").string();
    const auto scene = Scene::build([] {
        SceneDescription d;
        d.camera.width = 4;
        d.camera.height = 3;
        d.lights.resize(1);  // a point light: a scene needs something in it
        d.lights[0].intensity = Rgb(1.f);
        return d;
    }());
    io::writeFilmExr(path, f, io::renderAttributes(r, RenderSettings{}, scene->camera(), "s"));
    const io::ExrLuminance e = io::readExrLuminance(path);
    ASSERT_EQ(e.Ybias.size(), 12u);
    EXPECT_FLOAT_EQ(e.Ybias[5], -0.1f);
    EXPECT_EQ(e.Ybias[4], 0.f);
    EXPECT_EQ(e.attrs.numbers.at("imphoton:estimated_error"), 0.05);
    EXPECT_EQ(e.attrs.numbers.at("imphoton:noise_error"), 0.03);
    EXPECT_EQ(e.attrs.numbers.at("imphoton:bias_error"), 0.04);
    Film plain(4, 3, {});
    plain.addPhase(PhaseImage{4, 3, std::vector<Rgb>(12, Rgb(1.f)), {}, {}});
    io::writeFilmExr(path, plain, {});
    EXPECT_TRUE(io::readExrLuminance(path).Ybias.empty());
    std::filesystem::remove(path);
}

TEST(Exr, AHeaderClaimingAHugeImageIsRefusedBeforeOpenExrAllocates) {
    // A valid 4 x 3 file whose dataWindow is patched to 2^20 x 2^20 pixels: refused by the
    // header check (OpenEXR itself would first allocate tables for a million scanlines).
    Film f(4, 3, {});
    f.addPhase(PhaseImage{4, 3, std::vector<Rgb>(12, Rgb(1.f)), {}, {}});
    const std::string path =
        (std::filesystem::temp_directory_path() / "imphoton_exr_huge_test.exr").string();
    io::writeFilmExr(path, f, {});
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = std::string("dataWindow") + '\0' + "box2i" + '\0';
    const size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos);
    const size_t value = at + key.size() + 4;
    const int32_t huge = (1 << 20) - 1;
    std::memcpy(&bytes[value + 8], &huge, 4);   // xMax (little endian, as on x86)
    std::memcpy(&bytes[value + 12], &huge, 4);  // yMax
    try {
        io::readExrLuminanceFromMemory(bytes, "huge.exr");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "huge.exr: image of 1048576 x 1048576 pixels is empty or too large");
    }
    std::ofstream(path, std::ios::binary) << bytes;
    EXPECT_THROW(io::readExrLuminance(path), InputError);
    std::filesystem::remove(path);
}
