#include "imphoton/hud/hud_regions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "imphoton/core/error.h"
#include "imphoton/hud/hud_polarization.h"

namespace imphoton::hud {

namespace {

enum class Seen { World, Symbol, Spot };

Vec3 reflect(Vec3 d, Vec3 n) {
    return d - n * (2.f * dot(d, n));
}

struct ChainResult {
    Seen seen = Seen::World;
    float cosWindshield = 0;
    Vec3d toEye, windshieldNormal;    ///< the reflected light's direction and the surface's
    uint32_t blockedBy = UINT32_MAX;  ///< material met instead of the expected one
    int stage = 0;                    ///< how many optical parts were reached
};

// Follows a camera ray: windshield reflection, concave mirror, fold mirror, LCD.
ChainResult followChain(const Scene& scene, const HudBuild& hud, Ray ray) {
    ChainResult out;
    const uint32_t expected[4] = {hud.windshieldMaterial, hud.concaveMaterial, hud.foldMaterial,
                                  hud.pguMaterial};
    for (int stage = 0; stage < 4; ++stage) {
        SurfaceHit h;
        if (!scene.intersect(ray, &h)) return out;
        if (h.materialId != expected[stage]) {
            out.blockedBy = h.materialId;
            return out;
        }
        out.stage = stage + 1;
        if (stage == 0) {
            out.cosWindshield = std::abs(dot(ray.d, h.ng));
            out.toEye = toDouble(-ray.d);
            out.windshieldNormal = toDouble(h.ng);
        }
        if (stage == 3) {
            const Material& m = scene.material(h.materialId);
            const float full = m.luminance.luminance();
            const float e = m.emission(h.uv, 1.f).luminance();
            // Texture values are 0 or 1 in the built-in pictures; 0.5 splits a file's too.
            out.seen = full > 0 && e > full * (m.blackLevel + 0.5f * (1.f - m.blackLevel))
                           ? Seen::Symbol
                           : Seen::Spot;
            if (full <= 0) out.seen = Seen::Spot;
            return out;
        }
        // The concave mirror's shading normal is the exact sphere normal.
        const Vec3 n = stage == 1 ? h.ns : h.ng;
        ray = scene.spawnRay(h, normalize(reflect(ray.d, n)));
    }
    return out;
}

cv::Mat toMat(const std::vector<uint8_t>& v, int w, int h) {
    return cv::Mat(h, w, CV_8UC1, const_cast<uint8_t*>(v.data())).clone();
}
std::vector<uint8_t> fromMat(const cv::Mat& m) {
    return std::vector<uint8_t>(m.datastart, m.dataend);
}
cv::Mat grow(const cv::Mat& m, int px) {
    cv::Mat out;
    cv::dilate(m, out, cv::getStructuringElement(cv::MORPH_RECT, {2 * px + 1, 2 * px + 1}));
    return out;
}
cv::Mat shrink(const cv::Mat& m, int px) {
    cv::Mat out;
    cv::erode(m, out, cv::getStructuringElement(cv::MORPH_RECT, {2 * px + 1, 2 * px + 1}));
    return out;
}

}  // namespace

HudRegions traceRegions(const Scene& scene, const HudBuild& hud, int sub) {
    const Camera& cam = scene.camera();
    HudRegions r;
    r.width = cam.width();
    r.height = cam.height();
    const size_t n = static_cast<size_t>(r.width) * r.height;
    std::vector<uint8_t> allSym(n, 0), allSpot(n, 0), anySym(n, 0), anyLcd(n, 0), allWorld(n, 0);
    r.chainFactor.assign(n, 0.f);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            int sym = 0, spot = 0;
            double factor = 0;
            for (int j = 0; j < sub; ++j)
                for (int i = 0; i < sub; ++i) {
                    auto ray = cam.generateRay(static_cast<float>(x) + (i + 0.5f) / sub,
                                               static_cast<float>(y) + (j + 0.5f) / sub);
                    if (!ray) continue;
                    const ChainResult c = followChain(scene, hud, *ray);
                    if (c.seen == Seen::World) continue;
                    (c.seen == Seen::Symbol ? sym : spot) += 1;
                    factor += renderedChainFactor(
                        hud.params, c.cosWindshield,
                        sunglassesAngle(hud.params, c.toEye, c.windshieldNormal));
                }
            const size_t p = static_cast<size_t>(y) * r.width + x;
            const int all = sub * sub;
            allSym[p] = sym == all ? 255 : 0;
            allSpot[p] = spot == all ? 255 : 0;
            anySym[p] = sym > 0 ? 255 : 0;
            anyLcd[p] = sym + spot > 0 ? 255 : 0;
            allWorld[p] = sym + spot == 0 ? 255 : 0;
            if (sym + spot > 0) r.chainFactor[p] = static_cast<float>(factor / (sym + spot));
        }
    const int w = r.width, h = r.height;
    // Symbol interior: one pixel in from its edge (the ghost is offset by about a pixel).
    cv::Mat sym = shrink(toMat(allSym, w, h), 1);
    // Spot: away from the symbol by two pixels and one pixel in from the LCD's edge.
    cv::Mat spot = shrink(toMat(allSpot, w, h), 1) & ~grow(toMat(anySym, w, h), 2);
    // Background: the world in a band 3..10 pixels outside the spot.
    const cv::Mat lcd = toMat(anyLcd, w, h);
    cv::Mat bg = grow(lcd, 10) & ~grow(lcd, 3) & toMat(allWorld, w, h);
    r.symbol = fromMat(sym);
    r.spot = fromMat(spot);
    r.background = fromMat(bg);
    r.symbolPixels = cv::countNonZero(sym);
    r.spotPixels = cv::countNonZero(spot);
    r.backgroundPixels = cv::countNonZero(bg);
    // Pixel solid angle near the image centre for the visual sizes.
    const double pixelArcmin = double{cam.fovDeg()} * 60.0 / h;
    r.symbolArcmin =
        std::sqrt(static_cast<double>(cv::countNonZero(toMat(anySym, w, h)))) * pixelArcmin;
    r.spotArcmin = std::sqrt(static_cast<double>(cv::countNonZero(lcd))) * pixelArcmin;
    return r;
}

void verifyHud(const Scene& scene, const HudBuild& hud, const std::string& label) {
    const HudParams& p = hud.params;
    const HudOptics& o = hud.optics;
    const Vec3d origin = scene.origin();
    const char* stageName[4] = {
        "the eye and the windshield", "the windshield and the concave mirror",
        "the concave mirror and the fold mirror", "the fold mirror and the LCD"};
    // Beam: the eyebox's centre, edges and corners over the field's centre, edges and
    // corners.
    for (int ex = -1; ex <= 1; ++ex)
        for (int ez = -1; ez <= 1; ++ez)
            for (int a = -1; a <= 1; ++a)
                for (int b = -1; b <= 1; ++b) {
                    const Vec3d e = o.eyeCentre + Vec3d{0.9 * ex * p.eyeboxWidth / 2, 0,
                                                        0.9 * ez * p.eyeboxHeight / 2};
                    const Vec3d target =
                        o.eyeCentre + viewDirection(o, 0.95 * a * p.imageFovHDeg / 2,
                                                    0.95 * b * p.imageFovVDeg / 2) *
                                          p.virtualImageDistance;
                    Ray ray;
                    ray.o = toFloat(e - origin);
                    ray.d = toFloat(normalize(target - e));
                    const ChainResult c = followChain(scene, hud, ray);
                    // From the eyebox's edges the spherical mirror's aberrations move the
                    // image point on the LCD, so only the mirrors are checked there.
                    const int needed = (ex == 0 && ez == 0) ? 4 : 3;
                    if (c.stage >= needed) continue;
                    std::string by = c.blockedBy == UINT32_MAX
                                         ? "nothing (the ray escapes)"
                                         : "'" + scene.material(c.blockedBy).name + "'";
                    throw InputError(label +
                                     ": hud.optics: the beam from the eyebox to the LCD is cut "
                                     "between " +
                                     std::string(stageName[c.stage]) + " by " + by +
                                     ": the mirrors, the LCD or the dashboard opening are in "
                                     "each other's way");
                }
    // The outlines of the mirrors and the LCD must not pierce another optical part.
    auto outline = [](const Rect& r, int perSide) {
        std::vector<Vec3d> pts;
        const double s[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < perSide; ++i) {
                const double t = static_cast<double>(i) / perSide;
                const double u = s[k][0] + (s[k + 1][0] - s[k][0]) * t;
                const double v = s[k][1] + (s[k + 1][1] - s[k][1]) * t;
                pts.push_back(r.centre + r.axisU * (0.999 * u * r.halfU) +
                              r.axisV * (0.999 * v * r.halfV));
            }
        return pts;
    };
    auto checkOutline = [&](std::vector<Vec3d> pts, uint32_t own, const std::string& name) {
        for (size_t i = 0; i < pts.size(); ++i) {
            const Vec3d a = pts[i], b = pts[(i + 1) % pts.size()];
            Ray ray;
            ray.o = toFloat(a - origin);
            ray.d = toFloat(normalize(b - a));
            ray.tMax = static_cast<float>(length(b - a));
            SurfaceHit h;
            if (!scene.intersect(ray, &h) || h.materialId == own) continue;
            if (h.materialId == hud.concaveMaterial || h.materialId == hud.foldMaterial ||
                h.materialId == hud.pguMaterial || h.materialId == hud.windshieldMaterial)
                throw InputError(label + ": hud.optics: the " + name + " intersects '" +
                                 scene.material(h.materialId).name + "'");
        }
    };
    checkOutline(outline(o.fold, 1), hud.foldMaterial, "fold mirror");
    checkOutline(outline(o.pgu, 1), hud.pguMaterial, "LCD");
    std::vector<Vec3d> rim = outline(o.concave, 8);
    for (Vec3d& q : rim) q = concaveSurfacePoint(o, q);
    checkOutline(rim, hud.concaveMaterial, "concave mirror");
}

}  // namespace imphoton::hud
