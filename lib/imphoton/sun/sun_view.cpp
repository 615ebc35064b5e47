#include "imphoton/sun/sun_view.h"

#include <cmath>
#include <map>
#include <numbers>

#include "imphoton/integrators/window_chain.h"

namespace imphoton::sun {

const SunLight* findSun(const Scene& scene) {
    for (const Light& l : scene.lights())
        if (const auto* s = std::get_if<SunLight>(&l)) return s;
    return nullptr;
}

SunView viewSun(const Scene& scene, const SunLight& sun, Vec3 eye, Vec3 view, int samplesPerSide) {
    const int n = std::max(1, samplesPerSide);
    const double total = static_cast<double>(n) * n;
    // The disc's solid angle, 2 pi (1 - cos a); its normal illuminance, L pi sin² a.
    const double omega = 2 * std::numbers::pi * double{sun.oneMinusCosMax};
    const double oneMinusCos = sun.oneMinusCosMax;
    const double sin2 = oneMinusCos * (2 - oneMinusCos);
    const double L = sun.radiance.luminance();

    SunView v;
    v.normalIlluminanceLx = L * std::numbers::pi * sin2;
    double sumT = 0, sumTCos = 0;
    Vec3 sumDir;
    int visible = 0;
    std::map<uint32_t, int> blockers;
    uint64_t rays = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec2 u{(i + 0.5f) / n, (j + 0.5f) / n};
            const Vec3 w = normalize(sun.frame.toWorld(sampleUniformCone(u, sun.oneMinusCosMax)));
            SurfaceHit stopped;
            stopped.geomId = ~0u;
            const double t =
                windowTransmittance(scene, Ray{eye, w}, &rays, nullptr, &stopped).luminance();
            if (t > 0) {
                ++visible;
                sumT += t;
                sumTCos += t * double{std::max(0.f, dot(w, view))};
                sumDir += w;
            } else if (stopped.geomId != ~0u) {
                ++blockers[stopped.geomId];
            }
        }
    v.visibleFraction = visible / total;
    v.transmittance = visible ? sumT / visible : 0;
    v.solidAngleSr = omega * v.visibleFraction;
    v.luminanceCdM2 = L * v.transmittance;
    // Each stratum carries 1 / n² of the normal illuminance.
    v.eyeIlluminanceLx = v.normalIlluminanceLx * sumTCos / total;
    v.direction = visible ? normalize(sumDir) : sun.direction;
    v.angleFromViewDeg =
        std::acos(std::clamp(double{dot(sun.direction, view)}, -1.0, 1.0)) * 180 / std::numbers::pi;
    int most = 0;
    for (const auto& [geom, count] : blockers)
        if (count > most) most = count, v.blocker = scene.objectName(geom);
    return v;
}

}  // namespace imphoton::sun
