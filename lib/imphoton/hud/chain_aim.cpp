#include "imphoton/hud/chain_aim.h"

#include <cmath>

namespace imphoton::hud {

namespace {

std::optional<LcdPoint> landing(const HudOptics& o, Vec3d eye, Vec3d dir, WindshieldPath path,
                                ChainTrace* chain) {
    auto c = traceChain(o, eye, dir, path);
    if (!c) return std::nullopt;
    if (chain) *chain = *c;
    return LcdPoint{dot(c->onPgu - o.pgu.centre, o.pgu.axisU),
                    dot(c->onPgu - o.pgu.centre, o.pgu.axisV)};
}

}  // namespace

std::optional<Aim> aimAtLcd(const HudOptics& o, Vec3d eye, LcdPoint target, WindshieldPath path,
                            Vec3d guess) {
    // Tangent-plane parameters (a, b) around the guess; the map from them to the LCD is smooth
    // and nearly linear over the field, so Newton converges in a few steps.
    const Vec3d g = normalize(guess);
    const Vec3d e1 = normalize(cross(g, Vec3d{0, 0, 1}));
    const Vec3d e2 = cross(e1, g);
    auto dirOf = [&](double a, double b) { return normalize(g + e1 * a + e2 * b); };
    double a = 0, b = 0;
    constexpr double kTolerance = 1e-10, kStep = 1e-7;
    ChainTrace chain;
    auto here = landing(o, eye, dirOf(a, b), path, &chain);
    if (!here) return std::nullopt;
    for (int it = 0; it < 40; ++it) {
        const double ru = here->u - target.u, rv = here->v - target.v;
        if (std::hypot(ru, rv) < kTolerance) return Aim{dirOf(a, b), chain};
        auto pa = landing(o, eye, dirOf(a + kStep, b), path, nullptr);
        auto pb = landing(o, eye, dirOf(a, b + kStep), path, nullptr);
        if (!pa || !pb) return std::nullopt;
        const double j11 = (pa->u - here->u) / kStep, j21 = (pa->v - here->v) / kStep;
        const double j12 = (pb->u - here->u) / kStep, j22 = (pb->v - here->v) / kStep;
        const double det = j11 * j22 - j12 * j21;
        if (!(std::abs(det) > 0)) return std::nullopt;
        double da = -(j22 * ru - j12 * rv) / det, db = -(-j21 * ru + j11 * rv) / det;
        // Halve the step while it leaves the chain or does not reduce the residual.
        for (int k = 0; k < 30; ++k) {
            ChainTrace trial;
            auto next = landing(o, eye, dirOf(a + da, b + db), path, &trial);
            if (next && std::hypot(next->u - target.u, next->v - target.v) < std::hypot(ru, rv)) {
                a += da, b += db;
                here = next;
                chain = trial;
                break;
            }
            da *= 0.5, db *= 0.5;
            if (k == 29) return std::nullopt;
        }
    }
    return std::nullopt;
}

std::optional<double> imageVergence(const HudOptics& o, Vec3d eye, Vec3d dir, Vec3d axis,
                                    LcdPoint target, double step) {
    double t[2];
    for (int k = 0; k < 2; ++k) {
        const double h = k == 0 ? step : -step;
        auto a = aimAtLcd(o, eye + axis * h, target, WindshieldPath::Primary, dir);
        if (!a) return std::nullopt;
        t[k] = dot(a->dir, axis) / dot(a->dir, dir);
    }
    return (t[0] - t[1]) / (2 * step);
}

Vec3d guessDirection(const HudOptics& o, const HudParams& p, LcdPoint target) {
    const double hh = p.imageFovHDeg / 2, hv = p.imageFovVDeg / 2;
    return viewDirection(o, hh * target.u / o.pgu.halfU, hv * target.v / o.pgu.halfV);
}

}  // namespace imphoton::hud
