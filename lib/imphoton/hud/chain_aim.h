#pragma once
// Which direction from an eye point sees a given point of the LCD through the HUD's chain: the
// chain is traced from the eye (hud_optics.h traceChain) and the direction found by Newton's
// method on the landing point's LCD coordinates (finite-difference Jacobian). Deterministic,
// converged to 1e-10 m on the LCD — the basis of the optical analysis over the eyebox and of
// the automatic wedge angle.
#include <optional>

#include "imphoton/hud/hud_optics.h"

namespace imphoton::hud {

/// A point of the LCD in its own frame (metres along pgu.axisU = image right, pgu.axisV =
/// image up, from its centre).
struct LcdPoint {
    double u = 0, v = 0;
};

struct Aim {
    Vec3d dir;         ///< unit direction from the eye
    ChainTrace chain;  ///< the traced chain that lands on the point
};

/// The direction from `eye` that lands on `target` by `path`, starting from `guess`; nullopt
/// when the chain cannot be traced there (the ray misses a part) or Newton does not converge.
std::optional<Aim> aimAtLcd(const HudOptics& o, Vec3d eye, LcdPoint target, WindshieldPath path,
                            Vec3d guess);

/// Vergence (dioptres; < 0: a virtual image -1/V away) at `eye` of the primary image of
/// `target`, seen along `dir`, in the plane of the unit vector `axis` across it: the eye moved
/// by ±step along `axis` sees the point with tangent t(±step) about dir, and dt/dh = V (exact
/// for a point image, whose tangent is -h/D). Nullopt when the moved eye cannot aim at it.
std::optional<double> imageVergence(const HudOptics& o, Vec3d eye, Vec3d dir, Vec3d axis,
                                    LcdPoint target, double step = 0.002);

/// A first guess for the primary image of an LCD point: its place in the designed field of view.
Vec3d guessDirection(const HudOptics& o, const HudParams& p, LcdPoint target);

}  // namespace imphoton::hud
