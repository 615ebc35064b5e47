#include "imphoton/hud/hud_optics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <tuple>
#include <vector>

#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/core/math.h"
#include "imphoton/hud/chain_aim.h"
#include "imphoton/materials/fresnel.h"

namespace imphoton::hud {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& msg) {
    throw InputError("hud." + key + ": " + msg);
}

Vec3d reflect(Vec3d d, Vec3d n) {
    return d - n * (2 * dot(d, n));
}

// Ray–plane; nullopt when parallel or behind.
std::optional<double> hitPlane(Vec3d o, Vec3d d, Vec3d p, Vec3d n) {
    const double dn = dot(d, n);
    if (std::abs(dn) < 1e-12) return std::nullopt;
    const double t = dot(p - o, n) / dn;
    if (!(t > 1e-9)) return std::nullopt;
    return t;
}

// The concave surface: the intersection of the ray with the sphere (K, R) nearest to the
// mirror's vertex side (the cap around `vertex`).
std::optional<double> hitCap(Vec3d o, Vec3d d, Vec3d K, double R, Vec3d vertex) {
    const Vec3d f = o - K;
    const double b = dot(f, d), c = dot(f, f) - R * R;
    const double disc = b * b - c;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    std::optional<double> best;
    double bestDist = 0;
    for (double t : {-b - s, -b + s}) {
        if (!(t > 1e-9)) continue;
        const double dist = length(o + d * t - vertex);
        if (!best || dist < bestDist) best = t, bestDist = dist;
    }
    return best;
}

// Local coordinates of a point in a rectangle's frame.
void localUv(const Rect& r, Vec3d p, double* u, double* v) {
    *u = dot(p - r.centre, r.axisU);
    *v = dot(p - r.centre, r.axisV);
}

// Sizes a rectangle (centre and axes fixed) to hold the points, with a margin.
void fitRect(Rect* r, const std::vector<Vec3d>& pts, double relMargin, double absMargin) {
    double hu = 0, hv = 0;
    for (const Vec3d& p : pts) {
        double u, v;
        localUv(*r, p, &u, &v);
        hu = std::max(hu, std::abs(u));
        hv = std::max(hv, std::abs(v));
    }
    r->halfU = hu * (1 + relMargin) + absMargin;
    r->halfV = hv * (1 + relMargin) + absMargin;
}

}  // namespace

double surfaceReflectance(const HudParams& p, double cosI) {
    return fresnelDielectric(static_cast<float>(std::abs(cosI)),
                             static_cast<float>(p.windshieldIor));
}

double chainFactor(const HudParams& p, double cosI) {
    // The slab's inner surface plus its ghosts, R + (1 - R)² R (1 + R² + R⁴ + ...) =
    // R + (1 - R)² R / (1 - R²) (the light that the glass reflects back and forth between its
    // surfaces: each further ghost is offset by one more step, and for s light, R = 23 %, the
    // ones after the first add 2 % to the first two images), or the coating's reflectance.
    const double R = surfaceReflectance(p, cosI);
    const double w = p.windshieldModel == "coated" ? p.combinerReflectance
                                                   : R + (1 - R) * (1 - R) * R / (1 - R * R);
    return p.concaveReflectance * p.foldReflectance * w;
}

Vec3d viewDirection(const HudOptics& o, double rightDeg, double upDeg) {
    // Tangent-plane offsets around the look-down ray: a pinhole view of the virtual image.
    const Vec3d right{1, 0, 0};
    const Vec3d up = normalize(cross(right, o.viewDir));
    return normalize(o.viewDir + right * std::tan(rightDeg * kRadPerDeg) +
                     up * std::tan(upDeg * kRadPerDeg));
}

Vec3d concaveSurfacePoint(const HudOptics& o, Vec3d q) {
    if (o.flatConcave) return q;
    return o.centreOfCurvature + normalize(q - o.centreOfCurvature) * o.radiusOfCurvature;
}

Vec3d concaveNormalAt(const HudOptics& o, Vec3d onSurface) {
    if (o.flatConcave) return o.concaveNormal;
    return normalize(o.centreOfCurvature - onSurface);
}

namespace {

// Refraction of the travelling direction d at a surface whose normal m faces the incoming ray
// (dot(m, d) < 0), eta = n_incident / n_transmitted. Nullopt under total internal reflection.
std::optional<Vec3d> refractDir(Vec3d d, Vec3d m, double eta) {
    const double cosI = -dot(m, d);
    const double sin2T = eta * eta * (1 - cosI * cosI);
    if (sin2T >= 1) return std::nullopt;
    return normalize(d * eta + m * (eta * cosI - std::sqrt(1 - sin2T)));
}

// The windshield leg of a ray from the eye: sets the hit, the leaving point and the path's
// s/p factors; returns the direction towards the concave mirror.
std::optional<Vec3d> throughWindshield(const HudOptics& o, Vec3d origin, Vec3d dir,
                                       WindshieldPath path, ChainTrace* c) {
    auto tw = hitPlane(origin, dir, o.windshieldPoint, o.windshieldNormal);
    if (!tw) return std::nullopt;
    c->onWindshield = c->leavingWindshield = origin + dir * *tw;
    const double cosI = dot(dir, o.windshieldNormal);
    c->cosWindshield = std::abs(cosI);
    if (path == WindshieldPath::Primary) {
        if (o.twoSurfaces) {
            const FresnelSP r = fresnelDielectricSP(c->cosWindshield, o.windshieldIor);
            c->windshieldS = r.s, c->windshieldP = r.p;
        } else {
            c->windshieldS = c->windshieldP = o.combinerReflectance;
        }
        return reflect(dir, o.windshieldNormal);
    }
    if (!o.twoSurfaces) return std::nullopt;
    // Into the glass, off the outer surface, and out through the inner one again.
    const Vec3d n = cosI > 0 ? o.windshieldNormal : o.windshieldNormal * -1.0;
    const FresnelSP r1 = fresnelDielectricSP(c->cosWindshield, o.windshieldIor);
    auto t1 = refractDir(dir, n * -1.0, 1 / o.windshieldIor);
    if (!t1) return std::nullopt;
    auto t2 = hitPlane(c->onWindshield, *t1, o.outerPoint, o.outerNormal);
    if (!t2) return std::nullopt;
    const Vec3d onOuter = c->onWindshield + *t1 * *t2;
    const FresnelSP r2 = fresnelDielectricSP(-std::abs(dot(*t1, o.outerNormal)), o.windshieldIor);
    const Vec3d back = reflect(*t1, o.outerNormal);
    auto t3 = hitPlane(onOuter, back, o.windshieldPoint, o.windshieldNormal);
    if (!t3) return std::nullopt;
    c->leavingWindshield = onOuter + back * *t3;
    const FresnelSP r3 = fresnelDielectricSP(-std::abs(dot(back, n)), o.windshieldIor);
    auto out = refractDir(back, n, o.windshieldIor);
    if (!out) return std::nullopt;
    c->windshieldS = (1 - r1.s) * r2.s * (1 - r3.s);
    c->windshieldP = (1 - r1.p) * r2.p * (1 - r3.p);
    return out;
}

}  // namespace

std::optional<ChainTrace> traceChain(const HudOptics& o, Vec3d origin, Vec3d dir,
                                     WindshieldPath path) {
    ChainTrace c;
    auto d1 = throughWindshield(o, origin, dir, path, &c);
    if (!d1) return std::nullopt;
    std::optional<double> tc;
    if (o.flatConcave)
        tc = hitPlane(c.leavingWindshield, *d1, o.concave.centre, o.concaveNormal);
    else
        tc = hitCap(c.leavingWindshield, *d1, o.centreOfCurvature, o.radiusOfCurvature,
                    o.concave.centre);
    if (!tc) return std::nullopt;
    c.onConcave = c.leavingWindshield + *d1 * *tc;
    const Vec3d d2 = reflect(*d1, concaveNormalAt(o, c.onConcave));
    auto tf = hitPlane(c.onConcave, d2, o.fold.centre, o.fold.normal());
    if (!tf) return std::nullopt;
    c.onFold = c.onConcave + d2 * *tf;
    const Vec3d d3 = reflect(d2, o.fold.normal());
    auto tp = hitPlane(c.onFold, d3, o.pgu.centre, o.pgu.normal());
    if (!tp) return std::nullopt;
    c.onPgu = c.onFold + d3 * *tp;
    return c;
}

double imageVergenceAtEye(double objectDistance, double toMirror, double power) {
    // Light leaves the LCD diverging (vergence -1/s_o at the mirror), gains the mirror's power,
    // and travels toMirror to the eye: V' = V / (1 - d V).
    const double v = power - 1 / objectDistance;
    return v / (1 - toMirror * v);
}

double mirrorPowerForImage(double objectDistance, double toMirror, double incidence,
                           double imageDistance) {
    const double c = std::cos(incidence);
    const double target = -1 / imageDistance;
    auto mean = [&](double power) {
        return 0.5 * (imageVergenceAtEye(objectDistance, toMirror, power / c) +
                      imageVergenceAtEye(objectDistance, toMirror, power * c));
    };
    // The mean vergence rises monotonically from -1/(s_o + d) (no power) to +infinity (the
    // tangential image at the eye); bisect.
    double lo = 0, hi = (1 / toMirror + 1 / objectDistance) * c * (1 - 1e-9);
    for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (mean(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

namespace {

void checkParameterRanges(const HudParams& p) {
    if (!(p.virtualImageDistance > 0) && !(p.concaveShape == "flat" && p.virtualImageDistance == 0))
        fail("virtual_image.distance", "must be > 0");
    if (!(p.imageFovHDeg > 0 && p.imageFovHDeg < 40 && p.imageFovVDeg > 0 && p.imageFovVDeg < 20))
        fail("virtual_image.fov_deg", "must be [horizontal, vertical] in (0, 40) x (0, 20)");
    if (!(p.lookDownDeg > -10 && p.lookDownDeg < 20))
        fail("virtual_image.look_down_deg", "must be in (-10, 20)");
    if (!(p.rakeDeg > 10 && p.rakeDeg < 80)) fail("windshield.rake_deg", "must be in (10, 80)");
    if (!(p.windshieldDistance > 0.2)) fail("windshield.distance", "must be > 0.2 m");
    if (!(p.windshieldThickness > 0 && p.windshieldThickness < 0.05))
        fail("windshield.thickness", "must be in (0, 0.05) m");
    if (!(p.windshieldIor > 1 && p.windshieldIor < 3)) fail("windshield.ior", "must be in (1, 3)");
    if (p.windshieldModel != "slab" && p.windshieldModel != "wedge" &&
        p.windshieldModel != "coated")
        fail("windshield.model",
             "must be 'slab', 'wedge' or 'coated', got '" + p.windshieldModel + "'");
    if (!(std::abs(p.wedgeMrad) < 50)) fail("windshield.wedge_mrad", "must be in (-50, 50) mrad");
    if (p.concaveShape != "spherical" && p.concaveShape != "flat")
        fail("optics.concave_shape", "must be 'spherical' or 'flat', got '" + p.concaveShape + "'");
    if (p.combinerReflectance < 0 || p.combinerTransmittance < 0 ||
        p.combinerReflectance + p.combinerTransmittance > 1)
        fail("windshield.reflectance", "reflectance and transmittance must be >= 0 with sum <= 1");
    for (auto [key, v] : {std::pair{"optics.concave_distance", p.concaveDistance},
                          std::pair{"optics.fold_distance", p.foldDistance},
                          std::pair{"optics.pgu_distance", p.pguDistance}})
        if (!(v > 0.01)) fail(key, "must be > 0.01 m");
    for (auto [key, v] : {std::pair{"optics.concave_reflectance", p.concaveReflectance},
                          std::pair{"optics.fold_reflectance", p.foldReflectance},
                          std::pair{"pgu.reflectance", p.pguReflectance},
                          std::pair{"car.dashboard_reflectance", p.dashboardReflectance},
                          std::pair{"car.headliner_reflectance", p.headlinerReflectance},
                          std::pair{"car.body_reflectance", p.bodyReflectance}})
        if (!(v >= 0 && v <= 1)) fail(key, "must be in [0, 1]");
    if (!(p.ledLuminance >= 0)) fail("pgu.led_luminance", "must not be negative");
    if (!(p.contrastRatio >= 1)) fail("pgu.contrast_ratio", "must be >= 1");
    if (!(p.viewFovDeg > 0 && p.viewFovDeg < 170)) fail("view.fov_deg", "must be in (0, 170)");
    if (p.viewWidth < 8 || p.viewHeight < 8) fail("view.width", "the view must be >= 8 x 8 px");
    if (!(p.eyeboxWidth > 0 && p.eyeboxHeight > 0)) fail("eye.eyebox", "must be > 0");
    if (std::abs(p.eyeOffsetX) > p.eyeboxWidth / 2 + 1e-12 ||
        std::abs(p.eyeOffsetZ) > p.eyeboxHeight / 2 + 1e-12)
        fail("eye.offset", "(" + formatFixed(p.eyeOffsetX, 3) + ", " +
                               formatFixed(p.eyeOffsetZ, 3) + ") m lies outside the eyebox of " +
                               formatFixed(p.eyeboxWidth, 3) + " x " +
                               formatFixed(p.eyeboxHeight, 3) + " m");
}

// The car and the eye in it.
void placeCarAndEye(const HudParams& p, HudOptics& o) {
    o.eyeCentre = p.eyePosition;
    o.eye = p.eyePosition + Vec3d{p.eyeOffsetX, 0, p.eyeOffsetZ};
    o.carCentreX = p.eyePosition.x + p.driverOffset;
    if (!(p.dashboardHeight > 0.4)) fail("car.dashboard_height", "must be > 0.4 m");
    if (!(p.roofHeight > p.dashboardHeight + 0.2))
        fail("car.roof_height", "must be at least 0.2 m above the dashboard");
    if (!(p.cabinWidth > 0.8)) fail("car.cabin_width", "must be > 0.8 m");
    if (!(p.hoodLength >= 0)) fail("car.hood_length", "must not be negative");
    if (std::abs(p.driverOffset) > p.cabinWidth / 2 - 0.2)
        fail("car.driver_offset", "puts the driver less than 0.2 m from the car's side");
    const Vec3d eye = o.eyeCentre;
    if (eye.z > p.roofHeight - 0.05 || eye.z < p.dashboardHeight + 0.05)
        fail("eye.position", "the eye (z = " + formatFixed(eye.z, 3) +
                                 " m) must be inside the car: between the dashboard top (" +
                                 formatFixed(p.dashboardHeight, 3) + " m) and the roof (" +
                                 formatFixed(p.roofHeight, 3) + " m), 5 cm clear of both");
}

// The windshield where the look-down ray meets it; returns the ray reflected there.
Vec3d placeWindshield(const HudParams& p, HudOptics& o) {
    const Vec3d eye = o.eyeCentre;
    const double delta = p.lookDownDeg * kRadPerDeg, beta = p.rakeDeg * kRadPerDeg;
    o.viewDir = {0, std::cos(delta), -std::sin(delta)};
    o.windshieldNormal = {0, std::sin(beta), std::cos(beta)};
    const double cosI = dot(o.viewDir, o.windshieldNormal);
    if (!(cosI > 0.17))
        fail("windshield.rake_deg", "the look-down ray meets the windshield at more than 80°");
    o.incidenceDeg = std::acos(cosI) / kRadPerDeg;
    o.windshieldPoint = eye + o.viewDir * p.windshieldDistance;
    const Vec3d r1 = reflect(o.viewDir, o.windshieldNormal);
    if (!(r1.z < -0.1))
        fail("windshield.rake_deg", "the windshield reflects the view up, not into the dashboard");
    // The inner surface in the YZ plane: z - W.z = -(y - W.y) tan(beta) (it rises rearwards).
    const double tanB = std::tan(beta);
    o.windshieldBottomY = o.windshieldPoint.y + (o.windshieldPoint.z - p.dashboardHeight) / tanB;
    o.windshieldTopY = o.windshieldPoint.y - (p.roofHeight - o.windshieldPoint.z) / tanB;
    if (o.windshieldPoint.z <= p.dashboardHeight)
        fail("windshield.distance", "the look-down ray reaches the windshield below the dashboard");
    if (o.windshieldTopY < eye.y + 0.1)
        fail("car.roof_height", "the windshield meets the roof behind the driver's eye");
    o.hoodFrontY = o.windshieldBottomY + p.hoodLength;
    o.dashboardRearY = eye.y + 0.45;
    if (o.dashboardRearY > o.windshieldBottomY - 0.15)
        fail("windshield.distance", "leaves less than 15 cm of dashboard in front of the driver");
    return r1;
}

// The beam's directions after the concave mirror (rearwards, to the fold mirror) and after
// the fold mirror (forwards, to the LCD).
Vec3d foldBeam(const HudParams& p) {
    const double e2 = p.foldBeamElevationDeg * kRadPerDeg;
    return {0, -std::cos(e2), std::sin(e2)};
}
Vec3d pguBeam(const HudParams& p) {
    const double e3 = p.pguBeamElevationDeg * kRadPerDeg;
    return {0, std::cos(e3), std::sin(e3)};
}

// Mirrors and LCD along the unfolded axis, and the concave mirror's focal length for the
// virtual image distance.
void placeMirrors(const HudParams& p, Vec3d r1, HudOptics& o) {
    const Vec3d eye = o.eyeCentre;
    const double delta = p.lookDownDeg * kRadPerDeg;
    const Vec3d d2 = foldBeam(p), d3 = pguBeam(p);
    o.concave.centre = o.windshieldPoint + r1 * p.concaveDistance;
    const Vec3d n2 = normalize(d2 - r1);
    if (length(d2 - r1) < 1e-6)
        fail("optics.fold_beam_elevation_deg", "sends the beam straight back to the windshield");
    o.fold.centre = o.concave.centre + d2 * p.foldDistance;
    if (length(d3 - d2) < 1e-6)
        fail("optics.pgu_beam_elevation_deg", "makes the fold mirror a pass-through");
    const Vec3d n1 = normalize(d3 - d2);
    o.pgu.centre = o.fold.centre + d3 * p.pguDistance;

    o.objectDistance = p.foldDistance + p.pguDistance;
    o.concaveNormal = n2;
    o.concaveIncidenceDeg = std::acos(std::clamp(dot(r1 * -1.0, d2), -1.0, 1.0)) / 2 / kRadPerDeg;
    const double toMirror = p.windshieldDistance + p.concaveDistance;
    if (p.concaveShape == "flat") {
        o.flatConcave = true;
        o.virtualImageDistance = toMirror + o.objectDistance;
        if (p.virtualImageDistance != 0 &&
            std::abs(p.virtualImageDistance - o.virtualImageDistance) > 1e-3)
            fail("virtual_image.distance",
                 "a flat projection mirror puts the virtual image at the unfolded path eye - "
                 "windshield - mirror - fold mirror - LCD (" +
                     formatFixed(o.virtualImageDistance, 3) +
                     " m): omit the key or give that distance");
        o.imageDistance = o.objectDistance;
        o.focalLength = o.radiusOfCurvature = std::numeric_limits<double>::infinity();
        o.magnification = 1;
        o.centreOfCurvature = o.concave.centre;
    } else {
        o.virtualImageDistance = p.virtualImageDistance;
        o.imageDistance = p.virtualImageDistance - toMirror;
        if (!(o.imageDistance > o.objectDistance * 1.05))
            fail("virtual_image.distance",
                 formatFixed(p.virtualImageDistance, 3) +
                     " m is too short for this layout: it must exceed "
                     "the unfolded path eye - windshield - concave mirror "
                     "- fold mirror - LCD (" +
                     formatFixed(toMirror + o.objectDistance * 1.05, 3) +
                     " m) for a magnified virtual image");
        const double power = mirrorPowerForImage(
            o.objectDistance, toMirror, o.concaveIncidenceDeg * kRadPerDeg, p.virtualImageDistance);
        o.focalLength = 1 / power;
        o.radiusOfCurvature = 2 * o.focalLength;
        o.magnification = o.imageDistance / o.objectDistance;
        o.centreOfCurvature = o.concave.centre + n2 * o.radiusOfCurvature;
    }
    if (o.virtualImageDistance * std::cos(delta) <= o.hoodFrontY - eye.y)
        fail("virtual_image.distance", formatFixed(o.virtualImageDistance, 3) +
                                           " m puts the virtual image inside the car: the hood "
                                           "ends " +
                                           formatFixed(o.hoodFrontY - eye.y, 3) +
                                           " m ahead of the eye");

    const Vec3d xAxis{1, 0, 0};
    o.concave.axisU = xAxis;
    o.concave.axisV = normalize(cross(n2, xAxis));
    o.fold.axisU = xAxis;
    o.fold.axisV = normalize(cross(n1, xAxis));
    // LCD: a provisional frame facing the fold mirror, replaced by the traced image axes.
    o.pgu.axisU = xAxis;
    o.pgu.axisV = normalize(cross(d3 * -1.0, xAxis));
}

// The LCD: square to the beam, then tilted by `tilt` (radians) about its horizontal axis, the
// top edge of the image towards the fold mirror for tilt > 0; its frame and size from the
// field of view traced from the eyebox centre onto that plane.
void fitLcd(const HudParams& p, HudOptics& o, double tilt) {
    const Vec3d eye = o.eyeCentre;
    const Vec3d np = pguBeam(p) * -1.0;  // facing the fold mirror
    const double hh = p.imageFovHDeg / 2, hv = p.imageFovVDeg / 2;
    auto onPgu = [&](double a, double b) {
        auto c = traceChain(o, eye, viewDirection(o, a, b));
        if (!c)
            fail("optics",
                 "the field of view cannot be traced from the eye through the concave and fold "
                 "mirrors to the LCD: the parts do not face each other");
        return c->onPgu;
    };
    // placeMirrors left a provisional plane square to the beam. The image axes come from the
    // edge midpoints on either side: the image of the horizontal centre line bows on the LCD
    // (the mirror's field curvature), so the centre and one side would tilt them.
    Vec3d n = np;
    for (int pass = 0; pass < 2; ++pass) {
        const Vec3d pc = onPgu(0, 0), pr = onPgu(hh, 0), pl = onPgu(-hh, 0);
        const Vec3d pu = onPgu(0, hv), pd = onPgu(0, -hv);
        auto inPlane = [&](Vec3d w) { return w - n * dot(w, n); };
        const Vec3d u = normalize(inPlane(pr - pl));
        const Vec3d v = normalize(inPlane(pu - pd) - u * dot(inPlane(pu - pd), u));
        o.pgu.centre = pc;
        o.pgu.axisU = u;
        o.pgu.axisV = v;
        if (pass == 1) break;
        o.pguMirrored = dot(cross(u, v), np) < 0;  // from the untilted frame
        if (tilt == 0) break;
        // The tilted plane through the centre: its normal turned about u, away from v.
        n = normalize(np * std::cos(tilt) - v * std::sin(tilt));
        Vec3d vt = normalize(cross(n, u));
        if (dot(vt, v) < 0) vt = vt * -1.0;
        o.pgu.axisV = vt;
    }
    o.pguTiltDeg = tilt / kRadPerDeg;
    fitRect(&o.pgu,
            {onPgu(hh, hv), onPgu(-hh, hv), onPgu(hh, -hv), onPgu(-hh, -hv), onPgu(hh, 0),
             onPgu(-hh, 0), onPgu(0, hv), onPgu(0, -hv)},
            0, 0);
}

// The LCD at the asked tilt.
void designLcd(const HudParams& p, HudOptics& o) {
    if (!(std::abs(p.pguTiltDeg) < 45)) fail("optics.pgu_tilt_deg", "must be in (-45, 45) deg");
    fitLcd(p, o, p.pguTiltDeg * kRadPerDeg);
}

// Mirror and dashboard apertures from the eyebox over the field of view.
void fitApertures(const HudParams& p, HudOptics& o) {
    const Vec3d eye = o.eyeCentre;
    const Vec3d xAxis{1, 0, 0};
    const double hh = p.imageFovHDeg / 2, hv = p.imageFovVDeg / 2;
    std::vector<Vec3d> onConcave, onFold, onDash;
    for (int ex = -1; ex <= 1; ++ex)
        for (int ez = -1; ez <= 1; ++ez)
            for (int a = -1; a <= 1; ++a)
                for (int b = -1; b <= 1; ++b) {
                    const Vec3d e = eye + Vec3d{ex * p.eyeboxWidth / 2, 0, ez * p.eyeboxHeight / 2};
                    // Aim each eye position at the same virtual image point.
                    const Vec3d target =
                        eye + viewDirection(o, a * hh, b * hv) * o.virtualImageDistance;
                    auto c = traceChain(o, e, normalize(target - e));
                    if (!c)
                        fail("optics",
                             "rays from the eyebox cannot be traced through the concave and fold "
                             "mirrors: "
                             "the parts do not face each other");
                    onConcave.push_back(c->onConcave);
                    onFold.push_back(c->onFold);
                    // Where the windshield-to-mirror leg crosses the dashboard top.
                    const Vec3d leg = c->onConcave - c->onWindshield;
                    const double t = (p.dashboardHeight - c->onWindshield.z) / leg.z;
                    onDash.push_back(c->onWindshield + leg * t);
                }
    fitRect(&o.concave, onConcave, 0.1, 0.005);
    fitRect(&o.fold, onFold, 0.1, 0.005);
    {
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (const Vec3d& q : onDash)
            x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
            y1 = std::max(y1, q.y);
        const double m = 0.01;
        o.dashOpening.centre = {(x0 + x1) / 2, (y0 + y1) / 2, p.dashboardHeight};
        o.dashOpening.axisU = xAxis;
        o.dashOpening.axisV = {0, 1, 0};
        o.dashOpening.halfU = (x1 - x0) / 2 + m;
        o.dashOpening.halfV = (y1 - y0) / 2 + m;
        if (o.dashOpening.centre.y + o.dashOpening.halfV >= o.windshieldBottomY ||
            o.dashOpening.centre.y - o.dashOpening.halfV <= o.dashboardRearY)
            fail("optics",
                 "the beam does not pass through the dashboard top between the "
                 "driver and the windshield");
    }
}

// Everything inside the dashboard, and the dashboard's floor below it.
void checkInsideDashboard(const HudParams& p, HudOptics& o) {
    double lowest = 1e9;
    auto corners = [](const Rect& r) {
        std::vector<Vec3d> c;
        for (int i = 0; i < 4; ++i)
            c.push_back(r.centre + r.axisU * ((i & 1) ? r.halfU : -r.halfU) +
                        r.axisV * ((i & 2) ? r.halfV : -r.halfV));
        return c;
    };
    struct Part {
        const char* key;
        const char* name;
        const Rect* rect;
    };
    for (const Part& part : {Part{"optics.concave_distance", "concave mirror", &o.concave},
                             Part{"optics.fold_distance", "fold mirror", &o.fold},
                             Part{"optics.pgu_distance", "LCD", &o.pgu}}) {
        const char* key = part.key;
        const char* name = part.name;
        const Rect* rect = part.rect;
        for (const Vec3d& q : corners(*rect)) {
            lowest = std::min(lowest, q.z);
            if (q.z > p.dashboardHeight - 0.005)
                fail(key, std::string("the ") + name +
                              " reaches above the dashboard top (z = " + formatFixed(q.z, 3) +
                              " m > " + formatFixed(p.dashboardHeight, 3) + " m)");
            if (q.y > o.windshieldBottomY - 0.005 || q.y < o.dashboardRearY + 0.005)
                fail(key, std::string("the ") + name +
                              " reaches outside the dashboard (y = " + formatFixed(q.y, 3) +
                              " m, the dashboard spans " + formatFixed(o.dashboardRearY, 3) +
                              " .. " + formatFixed(o.windshieldBottomY, 3) + " m)");
        }
    }
    o.dashboardFloorZ = lowest - 0.03;
    if (o.dashboardFloorZ < 0.3)
        fail("optics", "the optics reach below 0.33 m: deeper than a dashboard");
}

// The glass's outer surface for a wedge angle: through the point thickness t0 outside the
// inner one along the look-down ray, its normal tilted by the angle about the horizontal so that
// the glass thickens up the windshield (t = t0 + s tan(wedge), s measured up the slope).
void setOuterSurface(const HudParams& p, HudOptics& o, double wedgeRad) {
    const double beta = p.rakeDeg * kRadPerDeg;
    const Vec3d upSlope{0, -std::cos(beta), std::sin(beta)};
    o.wedgeMrad = wedgeRad * 1000;
    o.outerPoint = o.windshieldPoint + o.windshieldNormal * p.windshieldThickness;
    o.outerNormal =
        normalize(o.windshieldNormal * std::cos(wedgeRad) - upSlope * std::sin(wedgeRad));
}

// The glass's thickness where the inner surface meets the dashboard and the roof; both must be
// positive, or the two surfaces cross inside the windshield.
void checkWedgeThickness(const HudParams& p, const HudOptics& o) {
    for (auto [edge, y, z] : {std::tuple{"bottom", o.windshieldBottomY, p.dashboardHeight},
                              std::tuple{"top", o.windshieldTopY, p.roofHeight}}) {
        const Vec3d q{o.windshieldPoint.x, y, z};
        const double t =
            dot(o.outerPoint - q, o.outerNormal) / dot(o.windshieldNormal, o.outerNormal);
        if (!(t > 1e-4))
            fail("windshield.wedge_mrad",
                 formatFixed(o.wedgeMrad, 3) + " mrad makes the glass " + formatFixed(t * 1000, 3) +
                     " mm thick at the windshield's " + edge +
                     " edge: the two surfaces would cross (the glass must stay > 0.1 mm thick)");
    }
}

// The vertical offset (rad, up positive) of the ghost from the primary image of the LCD's centre
// seen from the eyebox centre.
double ghostVerticalOffset(const HudOptics& o) {
    const Vec3d up = normalize(cross(Vec3d{1, 0, 0}, o.viewDir));
    auto primary = aimAtLcd(o, o.eyeCentre, {}, WindshieldPath::Primary, o.viewDir);
    if (!primary) fail("optics", "the LCD's centre cannot be aimed at from the eyebox centre");
    auto ghost = aimAtLcd(o, o.eyeCentre, {}, WindshieldPath::Ghost, primary->dir);
    if (!ghost)
        fail("windshield.wedge_mrad",
             "the ghost of the LCD's centre cannot be traced through the glass");
    return dot(ghost->dir - primary->dir, up);
}

// The wedge: the given angle, or the one that puts the ghost of the image centre onto the
// primary image at the eyebox centre (secant iteration; the offset is nearly linear in it).
void designWedge(const HudParams& p, HudOptics& o) {
    o.twoSurfaces = p.windshieldModel != "coated";
    o.windshieldIor = p.windshieldIor;
    o.combinerReflectance = p.combinerReflectance;
    setOuterSurface(p, o, p.windshieldModel == "wedge" && !p.wedgeAuto ? p.wedgeMrad / 1000 : 0);
    if (p.windshieldModel == "wedge" && p.wedgeAuto) {
        double w0 = 0, f0 = ghostVerticalOffset(o);
        double w1 = 5e-4;
        setOuterSurface(p, o, w1);
        double f1 = ghostVerticalOffset(o);
        for (int i = 0; i < 20 && std::abs(f1) > 1e-9; ++i) {
            if (f1 == f0) break;
            const double w2 = w1 - f1 * (w1 - w0) / (f1 - f0);
            w0 = w1, f0 = f1, w1 = w2;
            if (!(std::abs(w1) < 0.05))
                fail("windshield.wedge_mrad", "no wedge angle within 50 mrad removes the ghost");
            setOuterSurface(p, o, w1);
            f1 = ghostVerticalOffset(o);
        }
    }
    if (o.twoSurfaces) checkWedgeThickness(p, o);
}

}  // namespace

HudOptics designOptics(const HudParams& p) {
    checkParameterRanges(p);
    HudOptics o;
    placeCarAndEye(p, o);
    const Vec3d r1 = placeWindshield(p, o);
    placeMirrors(p, r1, o);
    designLcd(p, o);
    designWedge(p, o);
    fitApertures(p, o);
    checkInsideDashboard(p, o);
    return o;
}

}  // namespace imphoton::hud
