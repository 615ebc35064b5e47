// The HUD's optical figures over the eyebox (hud/eyebox_optics.h) against closed forms: the
// slab's ghost from the beam offset 2 t tan(theta_t) cos(theta_i) and the Fresnel factors of its
// two surfaces, the wedge that removes the ghost, the plane-mirror HUD (no distortion, the image
// at the unfolded path), the concave mirror's image against Coddington's equations, and the
// binocular geometry; bad settings and wedge angles as exact errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "imphoton/core/error.h"
#include "imphoton/hud/eyebox_optics.h"
#include "imphoton/hud/hud_build.h"
#include "imphoton/materials/fresnel.h"

using namespace imphoton;
using namespace imphoton::hud;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kArcmin = std::numbers::pi / (180 * 60);

// By value: callers pass the temporary analysis.
EyePointOptics centreEye(const EyeboxOptics& r) {
    for (const EyePointOptics& e : r.eyes)
        if (e.name == "CE5") return e;
    throw std::runtime_error("no CE5");
}

HudParams planeMirrorHud() {
    HudParams p;
    p.concaveShape = "flat";
    p.virtualImageDistance = 0;  // follows from the layout
    p.hoodLength = 0.2;          // the image, 1.43 m away, must lie beyond the hood
    return p;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(EyeboxOptics, SlabGhostIsTheBeamOffsetSeenAtTheImageDistance) {
    // Two parallel surfaces t apart: the ray reflected by the outer one leaves parallel to the
    // inner one's, offset by 2 t tan(theta_t) cos(theta_i); seen at the image's distance D (the
    // vertical one: the offset lies in the plane of incidence) it is 2 t tan cos / D away.
    for (const HudParams& p : {HudParams{}, planeMirrorHud()}) {
        const HudOptics o = designOptics(p);
        const EyeboxOptics r = analyseEyebox(p, o, {});
        const EyePointOptics& e = centreEye(r);
        const double ti = o.incidenceDeg * kDeg;
        const double tt = std::asin(std::sin(ti) / p.windshieldIor);
        const double offset = 2 * p.windshieldThickness * std::tan(tt) * std::cos(ti);
        ASSERT_TRUE(e.ghostSeparationCentreArcmin && e.vidVM);
        const double expected = offset / *e.vidVM / kArcmin;
        EXPECT_NEAR(*e.ghostSeparationCentreArcmin, expected, 0.05 * expected)
            << p.concaveShape << " mirror";
    }
}

TEST(EyeboxOptics, SlabGhostRatioIsTheTwoSurfacesFresnelFactors) {
    // One ray, one polarisation: ghost / primary = T R' T / R with R' = R inside a parallel slab
    // (Stokes' relations), so (1 - R)², for s and p apart.
    const HudParams p;
    const HudOptics o = designOptics(p);
    auto primary = traceChain(o, o.eyeCentre, o.viewDir, WindshieldPath::Primary);
    auto ghost = traceChain(o, o.eyeCentre, o.viewDir, WindshieldPath::Ghost);
    ASSERT_TRUE(primary && ghost);
    const FresnelSP R = fresnelDielectricSP(std::cos(o.incidenceDeg * kDeg), p.windshieldIor);
    EXPECT_NEAR(primary->windshieldS, R.s, 1e-12);
    EXPECT_NEAR(primary->windshieldP, R.p, 1e-12);
    EXPECT_NEAR(ghost->windshieldS / primary->windshieldS, (1 - R.s) * (1 - R.s),
                0.01 * (1 - R.s) * (1 - R.s));
    EXPECT_NEAR(ghost->windshieldP / primary->windshieldP, (1 - R.p) * (1 - R.p),
                0.01 * (1 - R.p) * (1 - R.p));
    // The figures compare the ghost image of an LCD point with its primary image, seen 2.6'
    // apart: for s light, whose reflectance changes slowly with the angle, still (1 - R)² within
    // 1 %; unpolarised light averages numerator and denominator, not the ratios.
    const EyePointOptics& e = centreEye(analyseEyebox(p, o, {}));
    ASSERT_TRUE(e.ghostRatioCentreS && e.ghostRatioCentre);
    EXPECT_NEAR(*e.ghostRatioCentreS, (1 - R.s) * (1 - R.s), 0.01 * (1 - R.s) * (1 - R.s));
    const double unpolarised =
        (R.s * (1 - R.s) * (1 - R.s) + R.p * (1 - R.p) * (1 - R.p)) / (R.s + R.p);
    EXPECT_NEAR(*e.ghostRatioCentre, unpolarised, 0.01 * unpolarised);
    // The primary image's luminance factor: mirrors x the unpolarised Fresnel reflectance.
    EXPECT_NEAR(e.luminanceFactorCentre,
                p.concaveReflectance * p.foldReflectance * 0.5 * (R.s + R.p), 1e-9);
}

TEST(EyeboxOptics, AutoWedgeCollapsesTheGhostAtTheEyeboxCentre) {
    HudParams p;
    p.windshieldModel = "wedge";
    p.wedgeAuto = true;
    const HudOptics o = designOptics(p);
    // Thicker towards the top, by a fraction of a milliradian as laminated HUD windshields are.
    EXPECT_GT(o.wedgeMrad, 0.05);
    EXPECT_LT(o.wedgeMrad, 2.0);
    const EyeboxOptics r = analyseEyebox(p, o, {});
    const EyePointOptics& e = centreEye(r);
    ASSERT_TRUE(e.ghostSeparationCentreArcmin);
    EXPECT_LT(*e.ghostSeparationCentreArcmin, 0.5);
    // The slab's ghost at the same point, for comparison, is several arcminutes.
    const HudParams slab;
    const EyePointOptics& s = centreEye(analyseEyebox(slab, designOptics(slab), {}));
    EXPECT_GT(*s.ghostSeparationCentreArcmin, 4 * *e.ghostSeparationCentreArcmin + 1);
}

TEST(EyeboxOptics, WedgeIsBuiltIntoTheRenderedWindshield) {
    // The scene's windshield mesh has its outer corners on the wedged outer plane: thickness
    // t0 + s tan(wedge), s measured up the glass from the look-down ray's point.
    HudParams p;
    p.windshieldModel = "wedge";
    p.wedgeMrad = 1.0;
    SceneDescription scene;
    const HudBuild b = buildHud(p, &scene);
    const ObjectDesc* glass = nullptr;
    for (const ObjectDesc& obj : scene.objects)
        if (obj.name == "hud: windshield") glass = &obj;
    ASSERT_NE(glass, nullptr);
    const HudOptics& o = b.optics;
    const Vec3d upSlope{0, -std::cos(p.rakeDeg * kDeg), std::sin(p.rakeDeg * kDeg)};
    ASSERT_EQ(glass->mesh.positions.size(), 8u);
    for (int i = 0; i < 4; ++i) {
        const Vec3d inner = glass->mesh.positions[static_cast<size_t>(i)];
        const Vec3d outer = glass->mesh.positions[static_cast<size_t>(i + 4)];
        const double s = dot(inner - o.windshieldPoint, upSlope);
        EXPECT_NEAR(length(outer - inner), p.windshieldThickness + s * std::tan(1e-3), 1e-9);
        EXPECT_NEAR(dot(outer - o.outerPoint, o.outerNormal), 0, 1e-12);
    }
}

TEST(EyeboxOptics, PlaneMirrorHudHasNoDistortionAndTheImageAtTheUnfoldedPath) {
    const HudParams p = planeMirrorHud();
    const HudOptics o = designOptics(p);
    const double unfolded =
        p.windshieldDistance + p.concaveDistance + p.foldDistance + p.pguDistance;
    EXPECT_NEAR(o.virtualImageDistance, unfolded, 1e-12);
    const EyeboxOptics r = analyseEyebox(p, o, {});
    for (const EyePointOptics& e : r.eyes) {
        EXPECT_LT(e.distortionMaxMrad, 1e-6) << e.name;
        EXPECT_LT(std::abs(e.smileMrad) + std::abs(e.rotationMrad) + std::abs(e.anamorphicPercent),
                  1e-6)
            << e.name;
        EXPECT_LT(e.astigmatismDpt, 1e-6) << e.name;
    }
    const EyePointOptics& e = centreEye(r);
    ASSERT_TRUE(e.vidHM && e.vidVM);
    EXPECT_NEAR(*e.vidHM, unfolded, 1e-6 * unfolded);
    EXPECT_NEAR(*e.vidVM, unfolded, 1e-6 * unfolded);
    // Both eyes see the image centre where a point at the designed distance would be.
    for (const ImagePointOptics& q : e.points)
        if (q.lcd.u == 0 && q.lcd.v == 0) {
            ASSERT_TRUE(q.disparityMrad && q.dipvergenceMrad);
            EXPECT_NEAR(*q.disparityMrad, 0, 1e-4);
            EXPECT_NEAR(*q.dipvergenceMrad, 0, 1e-6);
        }
}

TEST(EyeboxOptics, ConcaveMirrorImageFollowsCoddingtonsEquations) {
    // At the eyebox centre the traced vergences match Coddington's oblique-mirror powers —
    // tangential (vertical) 2/(R cos theta), sagittal (horizontal) 2 cos theta / R — within 2 %,
    // and their dioptric mean puts the image at the asked distance.
    const HudParams p;
    const HudOptics o = designOptics(p);
    const EyePointOptics& e = centreEye(analyseEyebox(p, o, {}));
    const double so = o.objectDistance, d = p.windshieldDistance + p.concaveDistance;
    const double c = std::cos(o.concaveIncidenceDeg * kDeg), P = 2 / o.radiusOfCurvature;
    const double tangential = imageVergenceAtEye(so, d, P / c);
    const double sagittal = imageVergenceAtEye(so, d, P * c);
    EXPECT_NEAR(e.vergenceVDpt, tangential, 0.02 * std::abs(tangential));
    EXPECT_NEAR(e.vergenceHDpt, sagittal, 0.02 * std::abs(sagittal));
    ASSERT_TRUE(e.vidM);
    EXPECT_NEAR(*e.vidM, p.virtualImageDistance, 0.02 * p.virtualImageDistance);
    // The look-down angle of the image centre is the designed one.
    EXPECT_NEAR(e.lookDownDeg, p.lookDownDeg, 1e-6);
}

TEST(EyeboxOptics, GridsAreNamedAndPlacedOverTheEyebox) {
    const HudParams p;
    const EyeboxOptics r = analyseEyebox(p, designOptics(p), {});
    ASSERT_EQ(r.eyes.size(), 9u);
    const char* names[9] = {"UL1", "UE2", "UR3", "LFT4", "CE5", "R6", "LL7", "LE8", "LR9"};
    for (size_t i = 0; i < 9; ++i) {
        EXPECT_EQ(r.eyes[i].name, names[i]);
        EXPECT_EQ(r.eyes[i].points.size(), 45u);
    }
    // Upper left: the driver's left (-x), the eyebox's top (+z).
    EXPECT_NEAR(r.eyes[0].position.x, p.eyePosition.x - p.eyeboxWidth / 2, 1e-12);
    EXPECT_NEAR(r.eyes[0].position.z, p.eyePosition.z + p.eyeboxHeight / 2, 1e-12);
    // The chain is mirror-symmetric about the eyebox's vertical centre line: so is every figure.
    EXPECT_NEAR(r.eyes[3].distortionMaxMrad, r.eyes[5].distortionMaxMrad, 1e-6);
    EXPECT_NEAR(r.eyes[3].rotationMrad, -r.eyes[5].rotationMrad, 1e-6);
    EXPECT_NEAR(r.eyes[4].rotationMrad, 0, 1e-6);
}

TEST(EyeboxOptics, BadSettingsAreClearErrors) {
    const HudParams p;
    const HudOptics o = designOptics(p);
    auto with = [&](EyeboxSettings s) { return errorOf([&] { analyseEyebox(p, o, s); }); };
    EXPECT_EQ(with({0, 3, 9, 5, 0.065}), "--eyebox-grid 0x3: each count must be in 1 .. 25");
    EXPECT_EQ(with({1000, 1000, 9, 5, 0.065}),
              "--eyebox-grid 1000x1000: each count must be in 1 .. 25");
    EXPECT_EQ(with({3, 3, 1, 5, 0.065}), "--image-grid 1x5: each count must be in 2 .. 65");
    EXPECT_EQ(with({3, 3, 9, 5, 0.2}),
              "--ipd 0.200 m is wider than the eyebox (hud.eye.eyebox: 0.130 m wide): both eyes "
              "cannot be inside it");
}

TEST(EyeboxOptics, SelfIntersectingWedgeIsAnError) {
    HudParams p;
    p.windshieldModel = "wedge";
    p.wedgeMrad = -20;
    EXPECT_EQ(errorOf([&] { designOptics(p); }),
              "hud.windshield.wedge_mrad: -20.000 mrad makes the glass -7.709 mm thick at the "
              "windshield's top edge: the two surfaces would cross (the glass must stay > 0.1 mm "
              "thick)");
}

TEST(EyeboxOptics, TiltedLcdTurnsItsTopTowardsTheFoldMirror) {
    HudParams p;
    p.pguTiltDeg = 10;
    const HudOptics o = designOptics(p);
    // The central ray arrives along the beam from the fold mirror; the panel's normal is 10°
    // off it, and the image's top edge (axisV) leans towards the mirror.
    const Vec3d towardsFold = normalize(o.fold.centre - o.pgu.centre);
    EXPECT_NEAR(std::acos(std::abs(dot(o.pgu.normal(), towardsFold))) / kDeg, 10, 1e-6);
    EXPECT_GT(dot(o.pgu.axisV, towardsFold), 0.1);
    EXPECT_NEAR(o.pguTiltDeg, 10, 1e-12);
}

TEST(EyeboxOptics, LcdTiltLeavesTheObliqueSpheresFieldCurvature) {
    // Square to the beam, the image's vertical vergence changes by tenths of a dioptre from the
    // top row to the bottom one. A tilted panel (the Scheimpflug remedy for a leaning image)
    // changes that spread by a few hundredths per 10 degrees only: it comes from the sphere's
    // obliquity varying over the field, which the mirror must correct.
    auto spread = [](double tiltDeg) {
        HudParams p;
        p.pguTiltDeg = tiltDeg;
        const EyePointOptics& e = centreEye(analyseEyebox(p, designOptics(p), {}));
        double lo = INFINITY, hi = -INFINITY;
        for (const ImagePointOptics& q : e.points)
            if (q.lcd.u == 0 && q.traced)
                lo = std::min(lo, q.vergenceVDpt), hi = std::max(hi, q.vergenceVDpt);
        return hi - lo;
    };
    const double square = spread(0), back = spread(-10), forward = spread(10);
    EXPECT_GT(square, 0.3);
    EXPECT_LT(back, square);
    EXPECT_GT(forward, square);
    EXPECT_LT(forward - back, 0.25 * square);
}
