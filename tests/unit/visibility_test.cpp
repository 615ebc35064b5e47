// Adrian's threshold model against values computed from the published fits (Adrian 1989,
// Lighting Res. Technol. 21(4):181, as used in ANSI/IES RP-8), within 2 %, and the contrast measures on a synthetic target.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/analysis/contrast.h"
#include "imphoton/analysis/segmentation.h"
#include "imphoton/analysis/visibility.h"
#include "imphoton/core/error.h"

using namespace imphoton;
using namespace imphoton::analysis;

namespace {
double dl(double lb, double arcmin, double age, double t, double k) {
    VisibilityParams p;
    p.backgroundCdM2 = lb;
    p.targetArcmin = arcmin;
    p.ageYears = age;
    p.exposureS = t;
    p.k = k;
    return thresholdDeltaL(p);
}
}  // namespace

TEST(Adrian, PublishedPoints) {
    EXPECT_NEAR(dl(1, 10, 23, 2, 1), 0.0204, 0.02 * 0.0204);
    EXPECT_NEAR(dl(1, 10, 60, 0.2, 2.6), 0.143, 0.02 * 0.143);   // RP-8 parameters
    EXPECT_NEAR(dl(0.5, 7, 60, 0.2, 2.6), 0.157, 0.02 * 0.157);  // middle luminance range
    EXPECT_NEAR(dl(10, 4, 23, 2, 1), 0.302, 0.02 * 0.302);
    EXPECT_NEAR(dl(0.01, 10, 23, 2, 1), 0.00299, 0.02 * 0.00299);  // mesopic range
}

TEST(Adrian, BehavesLikeVision) {
    // Bigger targets, longer looks and younger eyes need less contrast.
    EXPECT_LT(dl(1, 20, 23, 2, 1), dl(1, 5, 23, 2, 1));
    EXPECT_LT(dl(1, 10, 23, 2, 1), dl(1, 10, 23, 0.1, 1));
    EXPECT_LT(dl(1, 10, 30, 2, 1), dl(1, 10, 70, 2, 1));
    // Weber's law at photopic levels: dL/L roughly constant for large targets.
    EXPECT_NEAR(dl(100, 60, 23, 2, 1) / 100, dl(1000, 60, 23, 2, 1) / 1000,
                0.5 * dl(100, 60, 23, 2, 1) / 100);
    VisibilityParams neg;
    neg.negativeContrast = true;
    EXPECT_GT(thresholdDeltaL(neg), 0.0);
    EXPECT_LE(thresholdDeltaL(neg), dl(1, 10, 23, 2, 1) * 1.0000001);
    VisibilityParams bad;
    bad.ageYears = 80;
    EXPECT_THROW(thresholdDeltaL(bad), InputError);
}

TEST(Contrast, SyntheticSymbolOnBackground) {
    // 20 x 20 image: a 4 x 4 symbol of 300 cd/m² on 100 cd/m², 1 arcmin² pixels, 10 cd/m² veil.
    ContrastInput in;
    in.width = in.height = 20;
    in.Y.assign(400, 100.f);
    in.target.assign(400, 0);
    in.background.assign(400, 0);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            const bool t = x >= 8 && x < 12 && y >= 8 && y < 12;
            in.Y[y * 20 + x] = t ? 300.f : 100.f;
            (t ? in.target : in.background)[y * 20 + x] = 1;
        }
    const double arcmin = 1.0 / 60 * 3.14159265358979 / 180;
    in.pixelSolidAngleSr = arcmin * arcmin;
    in.veilingCdM2 = 10;
    in.requiredVl = 5;
    const ContrastResult r = analyseContrast(in);
    EXPECT_DOUBLE_EQ(r.targetCdM2, 310);
    EXPECT_DOUBLE_EQ(r.backgroundCdM2, 110);
    EXPECT_NEAR(r.weber, 200.0 / 110, 1e-12);
    EXPECT_NEAR(r.michelson, 200.0 / 420, 1e-12);
    EXPECT_NEAR(r.ratio, 310.0 / 110, 1e-12);
    EXPECT_NEAR(r.targetArcmin, 2 * std::sqrt(16 / 3.14159265358979),
                1e-6);  // a disk of 16 arcmin²
    EXPECT_NEAR(r.visibilityLevel, 200 / r.thresholdDeltaLCdM2, 1e-9);
    EXPECT_TRUE(r.visible);
    // Bad input.
    ContrastInput bad = in;
    bad.target.assign(400, 0);
    try {
        analyseContrast(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "contrast: the target mask is empty");
    }
    bad = in;
    bad.background.resize(10);
    EXPECT_THROW(analyseContrast(bad), InputError);
    bad = in;
    bad.Y[0] = -3;
    EXPECT_THROW(analyseContrast(bad), InputError);
}

TEST(Segmentation, FindsABrightSymbolAndARingAroundIt) {
    analysis::LuminanceImage img{40, 30, std::vector<float>(1200, 50.f)};
    for (int y = 10; y < 16; ++y)
        for (int x = 12; x < 20; ++x) img.Y[y * 40 + x] = 800.f;  // a 8 x 6 symbol
    img.Y[3 * 40 + 3] = 900.f;  // a single hot pixel: removed by the opening
    const Segmentation s = segmentTarget(img, 3);
    int t = 0, b = 0;
    for (size_t i = 0; i < 1200; ++i) {
        t += s.target[i], b += s.background[i];
        EXPECT_FALSE(s.target[i] && s.background[i]);
    }
    EXPECT_EQ(t, 48);
    EXPECT_EQ(s.target[12 * 40 + 15], 1);
    EXPECT_EQ(s.target[3 * 40 + 3], 0);
    EXPECT_GT(b, 48);
    EXPECT_EQ(s.background[12 * 40 + 20], 0);  // the ring leaves a 1-pixel gap (x = 20) ...
    EXPECT_EQ(s.background[12 * 40 + 21], 1);  // ... and is 3 pixels wide (x = 21..23)
    EXPECT_EQ(s.background[12 * 40 + 23], 1);
    EXPECT_EQ(s.background[12 * 40 + 24], 0);
    EXPECT_GT(s.thresholdCdM2, 49.9);
    EXPECT_LT(s.thresholdCdM2, 800);
    analysis::LuminanceImage flat{10, 10, std::vector<float>(100, 5.f)};
    EXPECT_THROW(segmentTarget(flat), InputError);
}
