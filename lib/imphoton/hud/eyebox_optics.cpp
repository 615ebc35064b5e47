#include "imphoton/hud/eyebox_optics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/core/math.h"

namespace imphoton::hud {

namespace {

constexpr double kArcminPerRad = 180.0 * 60.0 / std::numbers::pi;
constexpr double kVergenceStep = 0.002;  // m: neighbouring rays, small against a pupil's reach
constexpr int kMaxEyeboxCount = 25, kMaxImageCount = 65;

double angleBetween(Vec3d a, Vec3d b) {
    // atan2 of cross and dot: accurate for the sub-milliradian angles of ghosts.
    return std::atan2(length(cross(a, b)), dot(a, b));
}

// The designed line of sight's frame: distortion and image motion are measured in its tangent
// plane, the same for every eye point, so that a rigid image (a plane mirror's) shows none.
struct ViewFrame {
    Vec3d centre, right, up;
    double tanX(Vec3d d) const { return dot(d, right) / dot(d, centre); }
    double tanY(Vec3d d) const { return dot(d, up) / dot(d, centre); }
    Vec3d dir(double x, double y) const { return normalize(centre + right * x + up * y); }
};

ViewFrame viewFrame(const HudOptics& o) {
    const Vec3d right{1, 0, 0};
    return {o.viewDir, right, normalize(cross(right, o.viewDir))};
}

// The primary ray passes every aperture: the windshield between dashboard and roof, the
// dashboard opening, the concave and fold mirrors (the LCD point is on the LCD by construction).
bool passesApertures(const HudParams& p, const HudOptics& o, const ChainTrace& c) {
    auto inside = [](const Rect& r, Vec3d q) {
        return std::abs(dot(q - r.centre, r.axisU)) <= r.halfU &&
               std::abs(dot(q - r.centre, r.axisV)) <= r.halfV;
    };
    if (c.onWindshield.y > o.windshieldBottomY || c.onWindshield.y < o.windshieldTopY) return false;
    const Vec3d leg = c.onConcave - c.leavingWindshield;
    if (!(leg.z < 0)) return false;
    const Vec3d dash =
        c.leavingWindshield + leg * ((p.dashboardHeight - c.leavingWindshield.z) / leg.z);
    if (!inside(o.dashOpening, dash)) return false;
    const Vec3d onTangent =
        c.onConcave - o.concaveNormal * dot(c.onConcave - o.concave.centre, o.concaveNormal);
    return inside(o.concave, onTangent) && inside(o.fold, c.onFold);
}

double luminanceFactor(const HudParams& p, const ChainTrace& c) {
    return p.concaveReflectance * p.foldReflectance * 0.5 * (c.windshieldS + c.windshieldP);
}

// Vergence in the plane of `axis` from neighbouring rays 2 mm to either side: small against
// a pupil's reach, large against the aiming's 1e-10 m.
std::optional<double> vergence(const HudOptics& o, Vec3d eye, Vec3d d, Vec3d axis,
                               LcdPoint target) {
    return imageVergence(o, eye, d, axis, target, kVergenceStep);
}

struct LineSight {
    Vec3d right, up;
};
LineSight lineSight(Vec3d d) {
    const Vec3d r = normalize(cross(d, Vec3d{0, 0, 1}));
    return {r, cross(r, d)};
}

std::optional<double> distanceOf(double vergenceDpt) {
    if (!(vergenceDpt < 0)) return std::nullopt;
    return -1 / vergenceDpt;
}

std::string eyeName(const EyeboxSettings& s, int col, int row) {
    // SAE J1757-2 numbers the nine measuring points of the eyebox from the upper left, row by
    // row, and names five of them: UE2 (upper), LFT4 (left), CE5 (centre), R6 (right) and LE8
    // (lower); the corners carry their numbers with U/L and L/R initials here.
    if (s.eyeboxColumns == 3 && s.eyeboxRows == 3) {
        static const char* names[9] = {"UL1", "UE2", "UR3", "LFT4", "CE5",
                                       "R6",  "LL7", "LE8", "LR9"};
        return names[row * 3 + col];
    }
    if (s.eyeboxColumns == 1 && s.eyeboxRows == 1) return "CE5";
    std::ostringstream name;
    name << 'r' << row + 1 << 'c' << col + 1;
    return name.str();
}

double gridCoordinate(int i, int n, double half) {
    return n == 1 ? 0 : -half + 2 * half * i / (n - 1);
}

// Least-squares line y = a + s x.
std::pair<double, double> fitLine(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
    mx /= static_cast<double>(x.size()), my /= static_cast<double>(x.size());
    double sxx = 0, sxy = 0;
    for (size_t i = 0; i < x.size(); ++i)
        sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
    const double s = sxx > 0 ? sxy / sxx : 0;
    return {my - s * mx, s};
}

// Static distortion of one eye point's traced grid:
//  - the ideal grid: tanX = a + sx u, tanY = b + sy v over the LCD coordinates (u, v), fitted
//    by least squares; each point's distortion is the angle between its direction and the
//    ideal one; anamorphic error = sx / sy - 1 (a square on the LCD seen as a rectangle);
//  - smile: the bow of the image's horizontal centre line, its ends' mean elevation minus its
//    middle's (positive: the ends are higher, a smile);
//  - rotation: the slope of that line (least squares), as an angle;
//  - keystone: the top row's width minus the bottom row's over their mean.
// These are our definitions of the SAE-style terms (SAE J1757-2 names them without formulas in
// what we could consult); each is a difference of tangent-plane coordinates, so mrad.
void staticDistortion(const ViewFrame& f, const EyeboxSettings& s, EyePointOptics& e) {
    std::vector<double> u, x, v, y;
    for (const ImagePointOptics& q : e.points)
        if (q.traced)
            u.push_back(q.lcd.u), x.push_back(q.tanX), v.push_back(q.lcd.v), y.push_back(q.tanY);
    if (u.size() < 3) return;
    const auto [ax, sx] = fitLine(u, x);
    const auto [ay, sy] = fitLine(v, y);
    double maxD = 0, sum2 = 0;
    for (ImagePointOptics& q : e.points) {
        if (!q.traced) continue;
        q.idealTanX = ax + sx * q.lcd.u, q.idealTanY = ay + sy * q.lcd.v;
        q.distortionMrad = 1000 * angleBetween(q.dir, f.dir(q.idealTanX, q.idealTanY));
        maxD = std::max(maxD, q.distortionMrad);
        sum2 += q.distortionMrad * q.distortionMrad;
    }
    e.distortionMaxMrad = maxD;
    e.distortionRmsMrad = std::sqrt(sum2 / static_cast<double>(u.size()));
    e.anamorphicPercent = sy != 0 ? 100 * (sx / sy - 1) : 0;

    auto at = [&](int col, int row) -> const ImagePointOptics& {
        return e.points[static_cast<size_t>(row * s.imageColumns + col)];
    };
    auto allTraced = [&](int row) {
        for (int c = 0; c < s.imageColumns; ++c)
            if (!at(c, row).traced) return false;
        return true;
    };
    // The centre line: the middle row, or the mean of the two middle ones.
    const int r0 = (s.imageRows - 1) / 2, r1 = s.imageRows / 2;
    const int c0 = (s.imageColumns - 1) / 2, c1 = s.imageColumns / 2, cl = s.imageColumns - 1;
    if (s.imageColumns >= 3 && allTraced(r0) && allTraced(r1)) {
        auto rowY = [&](int c) { return 0.5 * (at(c, r0).tanY + at(c, r1).tanY); };
        e.smileMrad = 1000 * (0.5 * (rowY(0) + rowY(cl)) - 0.5 * (rowY(c0) + rowY(c1)));
        std::vector<double> rx, ry;
        for (int c = 0; c < s.imageColumns; ++c)
            rx.push_back(0.5 * (at(c, r0).tanX + at(c, r1).tanX)), ry.push_back(rowY(c));
        e.rotationMrad = 1000 * std::atan(fitLine(rx, ry).second);
    }
    const int bottom = s.imageRows - 1;
    if (s.imageRows >= 2 && allTraced(0) && allTraced(bottom)) {
        const double wt = at(cl, 0).tanX - at(0, 0).tanX;
        const double wb = at(cl, bottom).tanX - at(0, bottom).tanX;
        e.keystonePercent = 100 * (wt - wb) / (0.5 * (wt + wb));
    }
}

// The sight line over the car's front: the higher of the lines grazing the dashboard's front
// edge (where it meets the windshield) and the hood's front edge; degrees below horizontal.
double lookOverDeg(const HudParams& p, const HudOptics& o, Vec3d eye) {
    const double dash = std::atan2(eye.z - p.dashboardHeight, o.windshieldBottomY - eye.y);
    const double hood = std::atan2(eye.z - (p.dashboardHeight - 0.12), o.hoodFrontY - eye.y);
    return std::min(dash, hood) / kRadPerDeg;
}

// The windshield's second-surface image of an LCD point whose primary image `primary` shows:
// its direction, its separation from the primary and its luminance relative to it
// (unpolarized light: the two states' sums; s and p apart where the primary has light of that
// state). None for the coated model or where the ghost path cannot be traced.
struct Ghost {
    Vec3d dir;
    double separationArcmin = 0, ratio = 0;
    std::optional<double> ratioS, ratioP;
};

std::optional<Ghost> ghostOf(const HudOptics& o, Vec3d eye, LcdPoint lcd, const Aim& primary) {
    if (!o.twoSurfaces) return std::nullopt;
    auto g = aimAtLcd(o, eye, lcd, WindshieldPath::Ghost, primary.dir);
    if (!g) return std::nullopt;
    const ChainTrace& pc = primary.chain;
    const ChainTrace& gc = g->chain;
    Ghost r;
    r.dir = g->dir;
    r.separationArcmin = angleBetween(primary.dir, g->dir) * kArcminPerRad;
    r.ratio = (gc.windshieldS + gc.windshieldP) / (pc.windshieldS + pc.windshieldP);
    if (pc.windshieldS > 0) r.ratioS = gc.windshieldS / pc.windshieldS;
    if (pc.windshieldP > 1e-12) r.ratioP = gc.windshieldP / pc.windshieldP;
    return r;
}

void imagePoints(const HudParams& p, const HudOptics& o, const EyeboxSettings& s,
                 const ViewFrame& f, EyePointOptics& e) {
    for (int row = 0; row < s.imageRows; ++row)
        for (int col = 0; col < s.imageColumns; ++col) {
            ImagePointOptics q;
            q.column = col, q.row = row;
            q.lcd = {gridCoordinate(col, s.imageColumns, o.pgu.halfU),
                     -gridCoordinate(row, s.imageRows, o.pgu.halfV)};
            auto a = aimAtLcd(o, e.position, q.lcd, WindshieldPath::Primary,
                              guessDirection(o, p, q.lcd));
            if (a) {
                q.traced = true;
                q.dir = a->dir;
                q.azimuthDeg = std::atan2(q.dir.x, q.dir.y) / kRadPerDeg;
                q.elevationDeg = std::asin(std::clamp(q.dir.z, -1.0, 1.0)) / kRadPerDeg;
                q.tanX = f.tanX(q.dir), q.tanY = f.tanY(q.dir);
                q.vignetted = !passesApertures(p, o, a->chain);
                q.luminanceFactor = luminanceFactor(p, a->chain);
                const LineSight ls = lineSight(q.dir);
                q.vergenceHDpt = vergence(o, e.position, q.dir, ls.right, q.lcd).value_or(NAN);
                q.vergenceVDpt = vergence(o, e.position, q.dir, ls.up, q.lcd).value_or(NAN);
                if (auto g = ghostOf(o, e.position, q.lcd, *a)) {
                    q.ghostSeparationArcmin = g->separationArcmin;
                    q.ghostRatio = g->ratio;
                    q.ghostRatioS = g->ratioS, q.ghostRatioP = g->ratioP;
                    q.ghostTanX = f.tanX(g->dir), q.ghostTanY = f.tanY(g->dir);
                }
            }
            e.points.push_back(q);
        }
}

void imageCentre(const HudParams& p, const HudOptics& o, EyePointOptics& e) {
    auto c = aimAtLcd(o, e.position, {}, WindshieldPath::Primary, guessDirection(o, p, {}));
    if (!c)
        throw InputError("hud: the LCD's centre cannot be seen from eye point " + e.name +
                         ": the chain does not reach it");
    const LineSight ls = lineSight(c->dir);
    e.vergenceHDpt = vergence(o, e.position, c->dir, ls.right, {}).value_or(NAN);
    e.vergenceVDpt = vergence(o, e.position, c->dir, ls.up, {}).value_or(NAN);
    e.astigmatismDpt = std::abs(e.vergenceHDpt - e.vergenceVDpt);
    e.vidHM = distanceOf(e.vergenceHDpt);
    e.vidVM = distanceOf(e.vergenceVDpt);
    e.vidM = distanceOf(0.5 * (e.vergenceHDpt + e.vergenceVDpt));
    e.lookDownDeg = -std::asin(std::clamp(c->dir.z, -1.0, 1.0)) / kRadPerDeg;
    e.lookOverDeg = lookOverDeg(p, o, e.position);
    e.luminanceFactorCentre = luminanceFactor(p, c->chain);
    if (auto g = ghostOf(o, e.position, {}, *c)) {
        e.ghostSeparationCentreArcmin = g->separationArcmin;
        e.ghostRatioCentre = g->ratio;
        e.ghostRatioCentreS = g->ratioS, e.ghostRatioCentreP = g->ratioP;
    }
    // The field of view between the images of the LCD's edge midpoints (NaN, written null,
    // where an edge cannot be aimed at from this eye point).
    auto fov = [&](LcdPoint a, LcdPoint b) {
        auto da = aimAtLcd(o, e.position, a, WindshieldPath::Primary, guessDirection(o, p, a));
        auto db = aimAtLcd(o, e.position, b, WindshieldPath::Primary, guessDirection(o, p, b));
        return da && db ? angleBetween(da->dir, db->dir) / kRadPerDeg
                        : std::numeric_limits<double>::quiet_NaN();
    };
    e.fovHDeg = fov({-o.pgu.halfU, 0}, {o.pgu.halfU, 0});
    e.fovVDeg = fov({0, -o.pgu.halfV}, {0, o.pgu.halfV});
}

void summarisePoints(EyePointOptics& e) {
    double lmin = INFINITY, lmax = 0, gmax = 0, lowest = -INFINITY;
    bool anyGhost = false;
    for (const ImagePointOptics& q : e.points) {
        if (!q.traced) continue;
        ++e.tracedPoints;
        if (q.vignetted) ++e.vignettedPoints;
        lmin = std::min(lmin, q.luminanceFactor), lmax = std::max(lmax, q.luminanceFactor);
        lowest = std::max(lowest, -q.elevationDeg);
        if (q.ghostSeparationArcmin)
            anyGhost = true, gmax = std::max(gmax, *q.ghostSeparationArcmin);
    }
    if (e.tracedPoints == 0) return;
    e.luminanceFactorMin = lmin, e.luminanceFactorMax = lmax;
    e.luminanceUniformity = lmax > 0 ? lmin / lmax : 0;
    e.lowestLookDownDeg = lowest;
    e.imageAboveHood = lowest < e.lookOverDeg;
    if (anyGhost) e.ghostSeparationMaxArcmin = gmax;
}

// Two eyes ipd apart about the eye point, moved inwards where one would leave the eyebox: the
// difference of their sight lines to each image point. Horizontal: convergence minus that of
// a point at the designed distance straight along the sight line (positive = converging more:
// the image seems nearer); vertical: the left eye's elevation minus the right's.
void binocular(const HudParams& p, const HudOptics& o, const EyeboxSettings& s, EyePointOptics& e) {
    const double reach = p.eyeboxWidth / 2 - s.ipd / 2;
    const double dx = std::clamp(e.position.x - o.eyeCentre.x, -reach, reach);
    e.headCentre = {o.eyeCentre.x + dx, e.position.y, e.position.z};
    const Vec3d half{s.ipd / 2, 0, 0};
    double dmin = INFINITY, dmax = -INFINITY, vmax = 0;
    bool any = false;
    for (ImagePointOptics& q : e.points) {
        if (!q.traced) continue;
        auto l = aimAtLcd(o, e.headCentre - half, q.lcd, WindshieldPath::Primary, q.dir);
        auto r = aimAtLcd(o, e.headCentre + half, q.lcd, WindshieldPath::Primary, q.dir);
        if (!l || !r) continue;
        const double conv = std::atan2(l->dir.x, l->dir.y) - std::atan2(r->dir.x, r->dir.y);
        const double horizontal = o.virtualImageDistance * std::cos(q.elevationDeg * kRadPerDeg);
        const double designed = 2 * std::atan(s.ipd / 2 / horizontal);
        q.disparityMrad = 1000 * (conv - designed);
        q.dipvergenceMrad = 1000 * (std::asin(l->dir.z) - std::asin(r->dir.z));
        dmin = std::min(dmin, *q.disparityMrad), dmax = std::max(dmax, *q.disparityMrad);
        vmax = std::max(vmax, std::abs(*q.dipvergenceMrad));
        any = true;
        if (q.lcd.u == 0 && q.lcd.v == 0) e.convergenceCentreMrad = 1000 * conv;
    }
    if (!any) return;
    e.disparityMinMrad = dmin, e.disparityMaxMrad = dmax, e.dipvergenceMaxMrad = vmax;
}

// Image motion between neighbouring eye points, per 10 mm of eye movement: each image point's
// change of direction, and that change less the image centre's (the dynamic distortion: how
// the image's shape swims as the head moves).
void acrossEyebox(const EyeboxSettings& s, EyeboxOptics& r) {
    auto eye = [&](int col, int row) -> const EyePointOptics& {
        return r.eyes[static_cast<size_t>(row * s.eyeboxColumns + col)];
    };
    auto compare = [&](const EyePointOptics& a, const EyePointOptics& b) {
        const double per10mm = 0.010 / length(b.position - a.position);
        const ImagePointOptics* ca = nullptr;
        const ImagePointOptics* cb = nullptr;
        for (size_t i = 0; i < a.points.size(); ++i)
            if (a.points[i].lcd.u == 0 && a.points[i].lcd.v == 0)
                ca = &a.points[i], cb = &b.points[i];
        for (size_t i = 0; i < a.points.size(); ++i) {
            const ImagePointOptics& qa = a.points[i];
            const ImagePointOptics& qb = b.points[i];
            if (!qa.traced || !qb.traced) continue;
            r.imageMotionMaxMradPer10mm = std::max(r.imageMotionMaxMradPer10mm,
                                                   1000 * angleBetween(qa.dir, qb.dir) * per10mm);
            double mx = qb.tanX - qa.tanX, my = qb.tanY - qa.tanY;
            if (ca && ca->traced && cb->traced)
                mx -= cb->tanX - ca->tanX, my -= cb->tanY - ca->tanY;
            r.dynamicDistortionMaxMradPer10mm =
                std::max(r.dynamicDistortionMaxMradPer10mm, 1000 * std::hypot(mx, my) * per10mm);
        }
    };
    for (int row = 0; row < s.eyeboxRows; ++row)
        for (int col = 0; col < s.eyeboxColumns; ++col) {
            if (col + 1 < s.eyeboxColumns) compare(eye(col, row), eye(col + 1, row));
            if (row + 1 < s.eyeboxRows) compare(eye(col, row), eye(col, row + 1));
        }
}

}  // namespace

void checkEyeboxSettings(const EyeboxSettings& s, const HudParams& p) {
    auto grid = [](const char* flag, int n, int m, int lo, int hi) {
        if (n < lo || n > hi || m < lo || m > hi)
            throw InputError(std::string(flag) + " " + std::to_string(n) + "x" + std::to_string(m) +
                             ": each count must be in " + std::to_string(lo) + " .. " +
                             std::to_string(hi));
    };
    grid("--eyebox-grid", s.eyeboxColumns, s.eyeboxRows, 1, kMaxEyeboxCount);
    grid("--image-grid", s.imageColumns, s.imageRows, 2, kMaxImageCount);
    if (!(s.ipd > 0)) throw InputError("--ipd " + formatFixed(s.ipd, 3) + ": must be > 0 m");
    if (s.ipd > p.eyeboxWidth)
        throw InputError("--ipd " + formatFixed(s.ipd, 3) +
                         " m is wider than the eyebox (hud.eye.eyebox: " +
                         formatFixed(p.eyeboxWidth, 3) + " m wide): both eyes cannot be inside it");
}

EyeboxOptics analyseEyebox(const HudParams& p, const HudOptics& o, const EyeboxSettings& s) {
    checkEyeboxSettings(s, p);
    EyeboxOptics r;
    r.settings = s;
    const ViewFrame f = viewFrame(o);
    for (int row = 0; row < s.eyeboxRows; ++row)
        for (int col = 0; col < s.eyeboxColumns; ++col) {
            EyePointOptics e;
            e.column = col, e.row = row;
            e.name = eyeName(s, col, row);
            e.position =
                o.eyeCentre + Vec3d{gridCoordinate(col, s.eyeboxColumns, p.eyeboxWidth / 2), 0,
                                    -gridCoordinate(row, s.eyeboxRows, p.eyeboxHeight / 2)};
            imageCentre(p, o, e);
            imagePoints(p, o, s, f, e);
            summarisePoints(e);
            staticDistortion(f, s, e);
            binocular(p, o, s, e);
            r.eyes.push_back(std::move(e));
        }
    r.vidMinM = INFINITY, r.vidMaxM = 0, r.lookDownMinDeg = INFINITY, r.lookDownMaxDeg = -INFINITY;
    for (const EyePointOptics& e : r.eyes) {
        const double vid = e.vidM.value_or(INFINITY);
        r.vidMinM = std::min(r.vidMinM, vid), r.vidMaxM = std::max(r.vidMaxM, vid);
        r.lookDownMinDeg = std::min(r.lookDownMinDeg, e.lookDownDeg);
        r.lookDownMaxDeg = std::max(r.lookDownMaxDeg, e.lookDownDeg);
        if (e.disparityMinMrad) {
            r.disparityMinMrad =
                std::min(r.disparityMinMrad.value_or(INFINITY), *e.disparityMinMrad);
            r.disparityMaxMrad =
                std::max(r.disparityMaxMrad.value_or(-INFINITY), *e.disparityMaxMrad);
            r.dipvergenceMaxMrad =
                std::max(r.dipvergenceMaxMrad.value_or(0), *e.dipvergenceMaxMrad);
        }
    }
    acrossEyebox(s, r);
    r.binocularWithinLimits = r.disparityMinMrad &&
                              *r.disparityMinMrad >= -r.limits.divergenceMrad &&
                              *r.disparityMaxMrad <= r.limits.convergenceMrad &&
                              *r.dipvergenceMaxMrad <= r.limits.dipvergenceMrad;
    return r;
}

}  // namespace imphoton::hud
