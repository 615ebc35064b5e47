// Glare metrics against values computed by hand from their sources (DGP: Wienold &
// Christoffersen 2006; UGR: CIE 117-1995; DGI: Hopkinson; veiling luminance: CIE 146:2002)
// and a synthetic image of a disk source on a uniform background, whose metrics have closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imphoton/analysis/glare.h"
#include "imphoton/core/error.h"

using namespace imphoton;
using namespace imphoton::analysis;

namespace {
constexpr double kPiD = std::numbers::pi;
double rad(double d) {
    return d * kPiD / 180;
}
Vec3d fromTauSigma(double tauDeg, double sigmaDeg) {
    const double t = rad(tauDeg), s = rad(sigmaDeg);
    return {std::sin(s) * std::sin(t), std::sin(s) * std::cos(t), std::cos(s)};
}
}  // namespace

TEST(Fisheye, PixelSolidAnglesSumToTheHemisphere) {
    for (Projection p : {Projection::Equidistant, Projection::Equisolid}) {
        const FisheyeGeometry g(p, 180, 1000, 1000);
        double om = 0, omCos = 0;
        for (int y = 0; y < 1000; ++y)
            for (int x = 0; x < 1000; ++x)
                if (g.inside(x, y)) {
                    om += g.solidAngle(x, y);
                    omCos += g.solidAngle(x, y) * std::cos(g.theta(x, y));
                }
        EXPECT_NEAR(om, 2 * kPiD, 0.002 * 2 * kPiD);
        EXPECT_NEAR(omCos, kPiD, 0.002 * kPiD);
    }
}

TEST(Glare, GuthPositionIndexMatchesTabulatedValues) {
    EXPECT_NEAR(positionIndex(fromTauSigma(90, 10)), 1.0898, 1e-4);
    EXPECT_NEAR(positionIndex(fromTauSigma(90, 30)), 1.4681, 1e-4);
    EXPECT_NEAR(positionIndex(fromTauSigma(0, 10)), 1.4345, 1e-4);
    EXPECT_NEAR(positionIndex(fromTauSigma(0, 30)), 3.3481, 1e-4);
    EXPECT_NEAR(positionIndex(fromTauSigma(45, 20)), 1.6905, 1e-4);
    EXPECT_NEAR(positionIndex({0, 0, 1}), 1.0, 1e-12);
    EXPECT_LE(positionIndex(fromTauSigma(0, 89)), 16.0);
    EXPECT_GT(positionIndex({0, -0.5, 0.866}), 1.0);  // Iwata below the line of sight
}

TEST(Glare, DgpWorkedValues) {
    EXPECT_NEAR(dgpFrom(2000, 5000.0 * 5000 * 0.01 / std::pow(2000, 1.87)), 0.2836, 1e-4);
    EXPECT_NEAR(dgpFrom(3000, 20000.0 * 20000 * 0.05 / (std::pow(3000, 1.87) * 1.5 * 1.5)), 0.3893,
                1e-4);
    EXPECT_NEAR(dgpFrom(6000, 1e5 * 1e5 * 0.002 / std::pow(6000, 1.87)), 0.5521, 1e-4);
    EXPECT_NEAR(dgpFrom(1000, 0), 0.2187, 1e-4);
    // Low-light correction below 1000 lx.
    // evalglare's factor exp(0.024 Ev - 4) / (1 + exp(0.024 Ev - 4)): 0.168 at 100 lx.
    const double f = std::exp(0.024 * 100 - 4) / (1 + std::exp(0.024 * 100 - 4));
    EXPECT_NEAR(dgpFrom(100, 0), (5.87e-5 * 100 + 0.16) * f, 1e-12);
    EXPECT_NEAR(f, 0.168, 1e-3);
}

TEST(Glare, CieDisabilityGlareWorkedValues) {
    // E = 10 lx, age 25, p = 1: 152.3, 25.86, 3.081, 0.740, 0.217 cd/m²; age 70: 231.3 ... 0.488.
    const double e = 10;
    EXPECT_NEAR(e * veilingFactor(1, 25, 1), 152.3, 0.1);
    EXPECT_NEAR(e * veilingFactor(2, 25, 1), 25.86, 0.01);
    EXPECT_NEAR(e * veilingFactor(5, 25, 1), 3.081, 0.001);
    EXPECT_NEAR(e * veilingFactor(10, 25, 1), 0.740, 0.001);
    EXPECT_NEAR(e * veilingFactor(20, 25, 1), 0.217, 0.001);
    EXPECT_NEAR(e * veilingFactor(1, 70, 1), 231.3, 0.1);
    EXPECT_NEAR(e * veilingFactor(20, 70, 1), 0.488, 0.001);
}

TEST(Glare, DiskSourceOnUniformBackgroundMatchesClosedForms) {
    // 180° equidistant fisheye; background 100 cd/m²; a disk of 20000 cd/m² and angular radius
    // 10° at the centre of view (P = 1). Continuous closed forms:
    //   omega = 2 pi (1 - cos a), Ev = pi Lb0 + (Ls - Lb0) pi sin² a, E_dir = Ls pi sin² a,
    //   Lb = (Ev - E_dir) / pi.
    const int n = 1201;
    const double lb0 = 100, ls = 20000, a = rad(10);
    const FisheyeGeometry g(Projection::Equidistant, 180, n, n);
    LuminanceImage img{n, n, std::vector<float>(static_cast<size_t>(n) * n, 0.f)};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            img.Y[static_cast<size_t>(y) * n + x] =
                g.inside(x, y) ? (g.theta(x, y) < a ? ls : lb0) : 0.f;
    GlareOptions opt;
    opt.thresholdCdM2 = 2000;
    const GlareResult r = analyseGlare(img, opt);
    ASSERT_EQ(r.sources.size(), 1u);
    const double omega = 2 * kPiD * (1 - std::cos(a));
    const double ev = kPiD * lb0 + (ls - lb0) * kPiD * std::sin(a) * std::sin(a);
    const double edir = ls * kPiD * std::sin(a) * std::sin(a);
    const double lb = (ev - edir) / kPiD;
    const double dgp =
        5.87e-5 * ev + 9.18e-2 * std::log10(1 + ls * ls * omega / std::pow(ev, 1.87)) + 0.16;
    const double ugr = 8 * std::log10(0.25 / lb * ls * ls * omega);
    const double dgi = 10 * std::log10(0.478 * std::pow(ls, 1.6) * std::pow(omega, 0.8) /
                                       (lb + 0.07 * std::sqrt(omega) * ls));
    EXPECT_NEAR(r.sources[0].solidAngleSr, omega, 0.005 * omega);
    EXPECT_NEAR(r.sources[0].luminanceCdM2, ls, 1e-6 * ls);
    EXPECT_NEAR(r.sources[0].positionIndex, 1.0, 1e-3);
    EXPECT_NEAR(r.evLx, ev, 0.005 * ev);
    EXPECT_NEAR(r.backgroundCdM2, lb, 0.005 * lb);
    EXPECT_NEAR(r.dgp, dgp, 0.005 * dgp);
    EXPECT_NEAR(r.ugr, ugr, 0.005 * ugr);
    EXPECT_NEAR(r.dgi, dgi, 0.005 * dgi);
    EXPECT_GT(r.veilingLuminanceCdM2, 0);
}

TEST(Glare, NoSourceAndBadPixels) {
    const int n = 101;
    LuminanceImage img{n, n, std::vector<float>(static_cast<size_t>(n) * n, 50.f)};
    const GlareResult r = analyseGlare(img, GlareOptions{});
    EXPECT_TRUE(r.sources.empty());
    EXPECT_NEAR(r.evLx, kPiD * 50, 0.01 * kPiD * 50);
    EXPECT_EQ(r.ugr, 0.0);
    EXPECT_NEAR(r.dgp, dgpFrom(r.evLx, 0), 1e-12);
    img.Y[5 * n + 7] = -1.f;
    try {
        analyseGlare(img, GlareOptions{});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "glare: pixel (7, 5) has a negative or non-finite luminance");
    }
    img.Y[5 * n + 7] = std::nanf("");
    EXPECT_THROW(analyseGlare(img, GlareOptions{}), InputError);
    EXPECT_THROW(analyseGlare(LuminanceImage{}, GlareOptions{}), InputError);
}

TEST(Glare, TaskZoneSetsTheThreshold) {
    // Background 100 cd/m², a task disk of 400 cd/m² at the centre, a 3000 cd/m² patch off axis:
    // with a task zone the threshold is 5 x 400 = 2000, so the patch is a source; with a factor
    // of 10 it is not.
    const int n = 201;
    const FisheyeGeometry g(Projection::Equidistant, 180, n, n);
    LuminanceImage img{n, n, std::vector<float>(static_cast<size_t>(n) * n, 100.f)};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double dx = x + 0.5 - 100.5, dy = y + 0.5 - 100.5;
            if (dx * dx + dy * dy < 100) img.Y[y * n + x] = 400.f;
            if (x >= 150 && x < 160 && y >= 95 && y < 105) img.Y[y * n + x] = 3000.f;
        }
    GlareOptions opt;
    opt.hasTaskZone = true;
    opt.taskX = opt.taskY = 100.5;
    opt.taskRadiusPx = 9;
    GlareResult r = analyseGlare(img, opt);
    EXPECT_NEAR(r.taskLuminanceCdM2, 400, 1e-3);
    EXPECT_NEAR(r.thresholdCdM2, 2000, 1e-2);
    EXPECT_EQ(r.sources.size(), 1u);
    opt.thresholdFactor = 10;
    r = analyseGlare(img, opt);
    EXPECT_TRUE(r.sources.empty());
}

TEST(Glare, DiscSmallerThanAPixelKeepsItsLuminanceAndItsEnergy) {
    // A solar disc (1.5e9 cd/m², 6.8e-5 sr) on a 500 cd/m² sky, 20° from the view in a
    // 64-pixel fisheye whose pixels are ~40x the disc. Drawn into its pixel, its energy
    // spreads over the pixel: the same Ev, but a source of diluted luminance. Added as a
    // disc, it is a source of its own luminance and solid angle, with the same Ev.
    const int n = 64;
    const FisheyeGeometry g(Projection::Equidistant, 180, n, n);
    const int px = 43, py = 32;  // a pixel right of the centre
    const Vec3d dir = g.direction(px, py);
    const double ls = 1.5e9, om = 6.8e-5, lb = 500;
    LuminanceImage sky{n, n, std::vector<float>(static_cast<size_t>(n) * n, float(lb))};
    LuminanceImage drawn = sky;
    const double pixOm = g.solidAngle(px, py);
    ASSERT_GT(pixOm, 20 * om);
    drawn.Y[static_cast<size_t>(py) * n + px] += float(ls * om / pixOm);

    GlareOptions opt;
    const GlareResult inPixel = analyseGlare(drawn, opt);
    opt.discs = {{dir, ls, om}};
    const GlareResult asDisc = analyseGlare(sky, opt);

    const double e = ls * om * dir.z;
    const double theta = std::acos(dir.z) / rad(1);
    EXPECT_NEAR(asDisc.evLx, inPixel.evLx, 1e-5 * asDisc.evLx);
    EXPECT_NEAR(asDisc.directEvLx, e, 1e-9 * e);
    ASSERT_EQ(asDisc.sources.size(), 1u);
    EXPECT_DOUBLE_EQ(asDisc.sources[0].luminanceCdM2, ls);
    EXPECT_DOUBLE_EQ(asDisc.sources[0].solidAngleSr, om);
    EXPECT_EQ(asDisc.sources[0].pixels, 0);
    ASSERT_EQ(inPixel.sources.size(), 1u);
    EXPECT_LT(inPixel.sources[0].luminanceCdM2, ls / 20);
    // The CIE veil of the disc at its angle, and a glare metric that sees L² omega, not
    // (L omega / omega_pixel)² omega_pixel.
    EXPECT_NEAR(asDisc.veilingLuminanceCdM2, e * veilingFactor(theta, 25, 1), 1e-9 * e);
    EXPECT_GT(asDisc.ugr, inPixel.ugr + 8 * std::log10(20.0));
    // Outside the field of view it is not counted.
    opt.fovDeg = 30;
    EXPECT_TRUE(analyseGlare(sky, opt).sources.empty());
    // A disc with a negative luminance is bad input.
    opt.discs = {{dir, -1, om}};
    try {
        analyseGlare(sky, opt);
        FAIL();
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(),
                     "glare: disc source 0 needs a direction, and a finite luminance and solid "
                     "angle >= 0");
    }
}
