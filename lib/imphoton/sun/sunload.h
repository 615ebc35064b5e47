#pragma once
// Sun-load: the sunlight that a HUD's optics bring onto its LCD. The optics that image the
// LCD for the eye also image the sun onto the LCD — through the windshield, off the concave
// and fold mirrors — and concentrate it: the panel's thermal limit, and (through the panel's
// own reflectance) a washed-out virtual image.
//
// Light that reaches the LCD through that specular chain is a caustic (L S* D): it is traced
// from the sun as the method's caustic photons are, not found by chance from the LCD. Each
// photon leaves a disc facing the sun that covers a sphere every such path enters (the
// dashboard opening of the housing), follows delta events (Fresnel reflection or
// transmission chosen by probability, mirrors) and counts where it first meets a non-delta
// surface, if that is the LCD's front. Light scattered diffusely on the way (dashboard,
// housing walls) is left out: it is the diffuse part, not the optics'. The estimate is
// unbiased; its standard error is the photons' own spread.
#include <cstdint>
#include <string>
#include <vector>

#include "imphoton/scene/scene.h"

namespace imphoton::sun {

/// A flat receiver (the LCD) in render coordinates: its rectangle, its material (hits on
/// other materials do not count), and the grid of bins its peak is found on.
struct Receiver {
    Vec3 centre, axisU, axisV;  ///< unit axes; the front faces axisU x axisV
    float halfU = 0, halfV = 0;
    uint32_t material = 0;
    int binsU = 24, binsV = 12;
    double area() const { return 4.0 * double{halfU} * double{halfV}; }
    double binArea() const { return area() / (static_cast<double>(binsU) * binsV); }
};

/// The sphere every path to the receiver enters: the photons are aimed at it.
struct Aim {
    Vec3 centre;
    float radius = 0;
};

struct LoadSettings {
    uint64_t photons = 200000;  ///< per sun direction (sunOnReceiver)
    uint64_t seed = 1;
    int maxDepth = 32;                  ///< delta events followed at most
    double angularDiameterDeg = 0.533;  ///< of the solar disc
};

/// Irradiance on the receiver per unit normal illuminance of the beam: concentrations.
struct ReceiverLoad {
    double mean = 0, meanStdErr = 0;  ///< over the receiver's area
    double peak = 0, peakStdErr = 0;  ///< the brightest bin
    int peakBinU = -1, peakBinV = -1;
    std::vector<double> bins, binStdErr;  ///< binsU x binsV, row v-major
    uint64_t photons = 0, hits = 0;
};

/// What a number of photons left on the receiver: per bin, the sum of their fluxes (per unit
/// normal illuminance of the beam, lm per lx) and of the squares; runs of photons add up.
struct ReceiverTally {
    std::vector<double> flux, flux2;
    uint64_t photons = 0, hits = 0;
    void add(const ReceiverTally& o);
    ReceiverLoad load(const Receiver& rx) const;
    /// As bytes, between the ranks of a shared run (core/process_team.h).
    std::string bytes() const;
    /// Throws std::logic_error on bytes that are not a tally's.
    static ReceiverTally fromBytes(const std::string& b);
};

/// Photons first .. first + count - 1 of a sun toward `toSun` (unit, render coordinates).
/// `stream` keeps the random numbers of different directions apart (the cell's index); the
/// result does not depend on the thread count.
ReceiverTally traceSunOnReceiver(const Scene& scene, const Receiver& rx, const Aim& aim, Vec3 toSun,
                                 const LoadSettings& s, uint64_t stream, uint64_t first,
                                 uint64_t count);

/// The same estimate by path tracing from the receiver: points uniform on its front,
/// cosine-weighted directions, delta events followed until the path leaves the scene, where
/// it counts if it is inside the solar disc (E = pi E[L] for cosine sampling). It must find a
/// 0.5° disc by chance: the reference the photons are measured against (BENCHMARKS.md,
/// `imphoton sunload --method pt`), unbiased but far noisier per sample.
ReceiverTally traceSunOnReceiverByPathTracing(const Scene& scene, const Receiver& rx, Vec3 toSun,
                                              const LoadSettings& s, uint64_t stream,
                                              uint64_t first, uint64_t count);

/// All s.photons at once.
ReceiverLoad sunOnReceiver(const Scene& scene, const Receiver& rx, const Aim& aim, Vec3 toSun,
                           const LoadSettings& s, uint64_t stream);

}  // namespace imphoton::sun
