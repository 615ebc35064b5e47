#include "imphoton/sun/sunload_map.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "imphoton/core/error.h"
#include "imphoton/core/stopwatch.h"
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
                      const std::atomic<bool>* stop, const ProcessTeam* team) {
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
    // The cells this process traces: at the zenith every azimuth is the same sun, one cell
    // computes it; with a team (core/process_team.h) the ranks take turns over the cells.
    const int ranks = team ? team->size() : 1, rank = team ? team->rank() : 0;
    std::vector<size_t> mine;
    for (size_t i = 0, k = 0; i < m.cells.size(); ++i) {
        if (m.cells[i].elevationDeg >= 90 && m.cells[i].azimuthDeg > 0) continue;
        if (static_cast<int>(k++ % static_cast<size_t>(ranks)) == rank) mine.push_back(i);
    }
    const Stopwatch clock;
    LoadSettings ls;
    ls.seed = s.seed;
    for (;;) {
        for (size_t i : mine) {
            const SunloadCell& c = m.cells[i];
            const Vec3 toSun = toFloat(vehicleSunDirection(c.azimuthDeg, c.elevationDeg));
            tallies[i].add(
                s.estimator->trace(*h.scene, h, toSun, ls, i, m.photonsPerCell, s.photonsPerRound));
        }
        m.photonsPerCell += s.photonsPerRound;
        ++m.rounds;
        m.timeS = clock.seconds();
        if (onRound && rank == 0) onRound(m.rounds, m.timeS);
        // The leader's clock and interrupt decide for every rank: the same rounds everywhere.
        std::string more(
            1, (stop && *stop) || timeBudgetReached(m.timeS, m.rounds, s.timeS) ? '\0' : '\1');
        if (team) team->broadcast(more);
        if (more[0] == '\0') break;
    }
    if (team && ranks > 1) {
        // Every rank's tallies to the leader: (cell, size, tally bytes) each.
        std::string b;
        for (size_t i : mine) {
            const std::string t = tallies[i].bytes();
            const uint64_t head[2] = {i, t.size()};
            b.append(reinterpret_cast<const char*>(head), sizeof head);
            b += t;
        }
        const std::vector<std::string> all = team->gather(b);
        if (rank != 0) return m;
        for (size_t r = 1; r < all.size(); ++r)
            for (size_t at = 0; at + 2 * sizeof(uint64_t) <= all[r].size();) {
                uint64_t head[2];
                std::memcpy(head, all[r].data() + at, sizeof head);
                at += sizeof head;
                if (head[0] >= tallies.size() || head[1] > all[r].size() - at)
                    throw std::logic_error("a rank's sun-load tallies are damaged");
                tallies[head[0]] = ReceiverTally::fromBytes(all[r].substr(at, head[1]));
                at += head[1];
            }
    }
    for (size_t i = 0; i < m.cells.size(); ++i) {
        const size_t from = m.cells[i].elevationDeg >= 90 ? (i / m.nAzimuth) * m.nAzimuth : i;
        m.cells[i].load = tallies[from].load(h.lcd);
        if (m.cells[i].load.peak > m.cells[m.worst].load.peak) m.worst = i;
    }
    return m;
}

}  // namespace imphoton::sun
