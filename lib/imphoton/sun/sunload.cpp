#include "imphoton/sun/sunload.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "imphoton/integrators/photon_common.h"
#include "imphoton/lights/sun.h"

namespace imphoton::sun {

namespace {

constexpr uint64_t kChunk = 4096;

// Per-bin sums of one chunk of photons: the flux each deposits and its square.
struct Sums {
    std::vector<double> flux, flux2;
    uint64_t hits = 0;
    explicit Sums(size_t n) : flux(n, 0.0), flux2(n, 0.0) {}
};

// The bin the hit falls in, or -1 off the receiver or on its back.
int binOf(const Receiver& rx, const SurfaceHit& hit, Vec3 d) {
    if (hit.materialId != rx.material) return -1;
    if (dot(d, cross(rx.axisU, rx.axisV)) >= 0) return -1;
    const Vec3 q = hit.p - rx.centre;
    const float u = (dot(q, rx.axisU) / rx.halfU + 1) * 0.5f;
    const float v = (dot(q, rx.axisV) / rx.halfV + 1) * 0.5f;
    if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return -1;
    const int bu = std::min(rx.binsU - 1, static_cast<int>(u * rx.binsU));
    const int bv = std::min(rx.binsV - 1, static_cast<int>(v * rx.binsV));
    return bv * rx.binsU + bu;
}

}  // namespace

ReceiverLoad sunOnReceiver(const Scene& scene, const Receiver& rx, const Aim& aim, Vec3 toSun,
                           const LoadSettings& s, uint64_t stream) {
    const SunLight sun = SunLight::make(toSun, Rgb(1.f), s.angularDiameterDeg);
    const size_t nBins = static_cast<size_t>(rx.binsU) * rx.binsV;
    const uint64_t nChunks = (s.photons + kChunk - 1) / kChunk;
    std::vector<Sums> chunks(nChunks, Sums(nBins));
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, nChunks, 1), [&](const auto& r) {
        for (uint64_t c = r.begin(); c < r.end(); ++c) {
            Sums& sums = chunks[c];
            uint64_t rays = 0;
            const uint64_t end = std::min(s.photons, (c + 1) * kChunk);
            for (uint64_t i = c * kChunk; i < end; ++i) {
                Pcg32 rng = Pcg32::forPath(s.seed, stream, kCausticStreamOffset + i);
                const Vec2 u1{rng.uniform(), rng.uniform()}, u2{rng.uniform(), rng.uniform()};
                const auto es = sun.sampleLe(u1, u2, rng, aim.centre, aim.radius);
                if (!es) continue;
                EmittedPath path{es->ray, es->weight, true};
                walkLightPath(scene, path, rng, s.maxDepth, nullptr, &rays,
                              [&](const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 d,
                                  const Rgb& beta, int) {
                                  if (bsdf.isDelta()) return LightWalk::Scatter;
                                  const int b = binOf(rx, hit, d);
                                  if (b >= 0) {
                                      const double f = beta.luminance();
                                      sums.flux[b] += f;
                                      sums.flux2[b] += f * f;
                                      ++sums.hits;
                                  }
                                  return LightWalk::Stop;
                              });
            }
        }
    });

    // Each photon deposits in one bin at most: the per-photon variance of a bin's irradiance
    // estimate is (E[X²] - E[X]²) / N with X the photon's flux over the bin's area.
    ReceiverLoad out;
    out.photons = s.photons;
    out.bins.assign(nBins, 0.0);
    out.binStdErr.assign(nBins, 0.0);
    const double n = static_cast<double>(s.photons);
    double total = 0, total2 = 0;
    for (size_t b = 0; b < nBins; ++b) {
        double f = 0, f2 = 0;
        for (const Sums& c : chunks) f += c.flux[b], f2 += c.flux2[b];
        total += f;
        total2 += f2;
        const double a = rx.binArea();
        out.bins[b] = f / (n * a);
        out.binStdErr[b] = std::sqrt(std::max(0.0, f2 / n - (f / n) * (f / n)) / n) / a;
        if (out.bins[b] > out.peak) {
            out.peak = out.bins[b];
            out.peakStdErr = out.binStdErr[b];
            out.peakBinU = static_cast<int>(b % rx.binsU);
            out.peakBinV = static_cast<int>(b / rx.binsU);
        }
    }
    for (const Sums& c : chunks) out.hits += c.hits;
    out.mean = total / (n * rx.area());
    out.meanStdErr =
        std::sqrt(std::max(0.0, total2 / n - (total / n) * (total / n)) / n) / rx.area();
    return out;
}

}  // namespace imphoton::sun
