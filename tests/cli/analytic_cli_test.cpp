// `imphoton render` on the analytic scenes of data/scenes/analytic, checked against their
// closed forms with the tolerance taken from the Y.stderr channel the renderer writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "imphoton/io/exr.h"
#include "support/cli_under_test.h"

using namespace imphoton;
namespace fs = std::filesystem;

namespace {

io::ExrLuminance renderWithCli(const std::string& scene) {
    const fs::path out = fs::temp_directory_path() / ("imphoton_cli_" + scene + ".exr");
    const std::string cmd = test::cliUnderTest() + " render " + IMPHOTON_DATA_DIR +
                            "/scenes/analytic/" + scene + ".json -o " + out.string() +
                            " --quiet > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return io::readExrLuminance(out.string());
}

// Mean and standard error of the mean of the pixels in the square [x0, x1) x [y0, y1).
std::pair<double, double> region(const io::ExrLuminance& e, int x0, int x1, int y0, int y1) {
    double s = 0, se2 = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const size_t i = static_cast<size_t>(y) * e.width + x;
            s += e.Y[i];
            se2 += double{e.Ystderr[i]} * e.Ystderr[i];
            ++n;
        }
    return {s / n, std::sqrt(se2) / n};
}

void expectClosedForm(const std::pair<double, double>& m, double exact) {
    EXPECT_LE(std::fabs(m.first - exact), 3 * m.second + 1e-6 * exact)
        << "computed " << m.first << " +- " << m.second << ", exact " << exact;
    EXPECT_LE(std::fabs(m.first - exact), 0.01 * exact)
        << "computed " << m.first << ", exact " << exact;
}

}  // namespace

TEST(AnalyticCli, PointSourceOverPlane) {
    const auto e = renderWithCli("point_plane");
    const double rho = 0.5, I = 100, h = 1, a = 3 * std::tan(15 * std::numbers::pi / 180);
    const double omega = 4 * std::asin(a * a / (a * a + h * h));
    expectClosedForm(region(e, 0, e.width, 0, e.height),
                     rho * I * omega / (std::numbers::pi * 4 * a * a));
    // The foot of the source, at the image centre: rho I / (pi h²) within the pixel spread.
    const auto centre = region(e, 15, 17, 15, 17);
    EXPECT_NEAR(centre.first, rho * I / std::numbers::pi, 0.005 * rho * I / std::numbers::pi);
}

TEST(AnalyticCli, PlaneUnderUniformSky) {
    const auto e = renderWithCli("sky_plane");
    expectClosedForm(region(e, 0, e.width, 0, e.height), 600.0);
}

TEST(AnalyticCli, FurnaceAtReflectance099) {
    const auto e = renderWithCli("furnace_099");
    expectClosedForm(region(e, 0, e.width, 0, e.height), 100.0);
}

TEST(AnalyticCli, MillimetrePlateOverTenKilometreGround) {
    const auto e = renderWithCli("tiny_optic");
    // The plate spans pixels x 5.4..16.4, y 8.7..19.7 (the camera is 0.1 mm, 0.2 mm off its
    // centre).
    expectClosedForm(region(e, 7, 15, 10, 18), 800.0);
    // The corners see the ground: rho_ground L_sky.
    expectClosedForm(region(e, 0, 3, 0, 3), 300.0);
}
