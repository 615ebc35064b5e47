#include "imphoton/sun/sunload_map.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include "imphoton/core/error.h"
#include "imphoton/hud/hud_optics.h"
#include "imphoton/sky/daylight.h"

namespace imphoton::sun {

namespace {

constexpr double kRad = std::numbers::pi / 180;

Vec3 toRender(Vec3d world, Vec3d origin) {
    return toFloat(world - origin);
}

// Steps that divide the range into whole cells: 360 / step azimuths, 90 / step + 1
// elevations (both ends).
int cellsOf(double range, double step, const char* key) {
    if (!(step > 0 && step <= range))
        throw InputError(std::string(key) + ": must be in (0, " +
                         std::to_string(static_cast<int>(range)) + "] degrees");
    return static_cast<int>(std::floor(range / step + 1e-9));
}

}  // namespace

Vec3d vehicleSunDirection(double azimuthDeg, double elevationDeg) {
    const double a = azimuthDeg * kRad, e = elevationDeg * kRad;
    return {std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e)};
}

HudLcd hudLcd(const hud::HudBuild& hud, Vec3d origin, double binMm) {
    HudLcd h;
    const hud::HudOptics& o = hud.optics;
    // The LCD as built: it faces the fold mirror, its u axis reversed when mirrored.
    const hud::Rect& r = o.pgu;
    Receiver& rx = h.lcd;
    rx.centre = toRender(r.centre, origin);
    rx.axisU = toFloat(o.pguMirrored ? r.axisU * -1.0 : r.axisU);
    rx.axisV = toFloat(r.axisV);
    rx.halfU = static_cast<float>(r.halfU);
    rx.halfV = static_cast<float>(r.halfV);
    rx.material = hud.pguMaterial;
    rx.binsU = std::max(4, static_cast<int>(std::lround(2e3 * r.halfU / binMm)));
    rx.binsV = std::max(4, static_cast<int>(std::lround(2e3 * r.halfV / binMm)));
    h.binSizeMm = 2e3 * r.halfU / rx.binsU;
    // The opening, widened by 2 cm: a ray displaced sideways by the windshield's refraction
    // (a few mm) still starts inside the aimed disc.
    const hud::Rect& op = o.dashOpening;
    h.aim.centre = toRender(op.centre, origin);
    h.aim.radius = static_cast<float>(std::hypot(op.halfU, op.halfV) + 0.02);
    const double cosI = std::cos(o.incidenceDeg * kRad);
    h.reflexPerLx =
        hud::chainFactor(hud.params, cosI) * hud.params.pguReflectance / std::numbers::pi;
    return h;
}

HudSunload makeHudSunload(const SceneDescription& full, const hud::HudBuild& hud, double binMm) {
    SceneDescription d;
    d.camera = full.camera;
    d.materials = full.materials;
    for (size_t i = 0; i < hud.objectCount; ++i)
        d.objects.push_back(full.objects[hud.firstObject + i]);
    HudSunload h;
    h.scene = Scene::build(d);
    static_cast<HudLcd&>(h) = hudLcd(hud, h.scene->origin(), binMm);
    return h;
}

SunloadMap sunloadMap(const HudSunload& h, const SunloadMapSettings& s,
                      const std::function<void(int, double)>& onRound,
                      const std::atomic<bool>* stop) {
    SunloadMap m;
    m.nAzimuth = cellsOf(360, s.azimuthStepDeg, "--azimuth-step");
    m.nElevation = cellsOf(90, s.elevationStepDeg, "--elevation-step") + 1;
    if (!(s.timeS >= 0)) throw InputError("--time: must be >= 0 s");
    for (int e = 0; e < m.nElevation; ++e)
        for (int a = 0; a < m.nAzimuth; ++a) {
            SunloadCell c;
            c.azimuthDeg = a * s.azimuthStepDeg;
            c.elevationDeg = std::min(90.0, e * s.elevationStepDeg);
            c.normalLx =
                sky::directNormalIlluminance(90 - c.elevationDeg, s.pressureMbar, s.dayOfYear,
                                             s.turbidity, sky::SkyCondition::Clear);
            m.cells.push_back(c);
        }
    std::vector<ReceiverTally> tallies(m.cells.size());
    const auto t0 = std::chrono::steady_clock::now();
    LoadSettings ls;
    ls.seed = s.seed;
    for (;;) {
        for (size_t i = 0; i < m.cells.size(); ++i) {
            const SunloadCell& c = m.cells[i];
            // At the zenith every azimuth is the same sun: one cell computes it.
            if (c.elevationDeg >= 90 && c.azimuthDeg > 0) continue;
            const Vec3 toSun = toFloat(vehicleSunDirection(c.azimuthDeg, c.elevationDeg));
            tallies[i].add(s.pathTracing ? traceSunOnReceiverByPathTracing(*h.scene, h.lcd, toSun,
                                                                           ls, i, m.photonsPerCell,
                                                                           s.photonsPerRound)
                                         : traceSunOnReceiver(*h.scene, h.lcd, h.aim, toSun, ls, i,
                                                              m.photonsPerCell, s.photonsPerRound));
        }
        m.photonsPerCell += s.photonsPerRound;
        ++m.rounds;
        m.timeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (onRound) onRound(m.rounds, m.timeS);
        if ((stop && *stop) || m.timeS * (m.rounds + 1) / m.rounds > s.timeS) break;
    }
    for (size_t i = 0; i < m.cells.size(); ++i) {
        const size_t from = m.cells[i].elevationDeg >= 90 ? (i / m.nAzimuth) * m.nAzimuth : i;
        m.cells[i].load = tallies[from].load(h.lcd);
        if (m.cells[i].load.peak > m.cells[m.worst].load.peak) m.worst = i;
    }
    return m;
}

}  // namespace imphoton::sun
