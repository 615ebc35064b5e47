#pragma once
// The BSDF contract shared by every material model.
//
// - All directions are in the local shading frame: z is the shading normal, which points to
//   the *outside* of the surface (the side its normal faces). wo and wi both point away
//   from the surface; wo is toward the camera (or the previous vertex), wi is sampled.
// - f(wo, wi) is the BSDF value without the cosine factor.
// - pdf(wo, wi) is a solid-angle density; delta lobes return 0 from pdf() and f() and are
//   only reachable through sample().
// - sample() returns f and pdf such that the path weight update is f * |cos(wi)| / pdf for
//   every lobe. For delta lobes f carries 1/|cos(wi)| and pdf is the discrete probability of
//   choosing that lobe; `delta` is set.
// - TransportMode::Radiance for camera paths (radiance flows toward wo), Importance for
//   photon paths. Refraction scales radiance by (n_o/n_i)^2 in Radiance mode only
//   (Veach's thesis §5.2, the non-symmetric BSDF due to refraction).
#include <optional>

#include "imphoton/core/rgb.h"
#include "imphoton/core/vec.h"

namespace imphoton {

enum class TransportMode { Radiance, Importance };

struct BsdfSample {
    Vec3 wi;
    Rgb f;
    float pdf = 0;
    bool delta = false;
    bool transmission = false;
    /// n(wi side) / n(wo side) for refraction, 1 otherwise: Russian roulette divides it out
    /// so that radiance scaling inside glass does not end paths (pbrt-v4 etaScale).
    float etaRel = 1.f;
};

/// The transmitted branch of a delta BSDF taken for certain: direction, throughput factor
/// f |cos| (no sampling probability divided out) and relative index.
struct DeltaTransmission {
    Vec3 wi;
    Rgb weight;
    float etaRel = 1.f;
};

namespace local {
inline float cosTheta(Vec3 w) {
    return w.z;
}
inline float absCosTheta(Vec3 w) {
    return std::fabs(w.z);
}
inline bool sameHemisphere(Vec3 a, Vec3 b) {
    return a.z * b.z > 0.f;
}
inline Vec3 reflectZ(Vec3 w) {
    return {-w.x, -w.y, w.z};
}
}  // namespace local

}  // namespace imphoton
