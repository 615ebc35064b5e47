#include "imphoton/sun/sunload.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "imphoton/integrators/camera_path.h"
#include "imphoton/integrators/photon_common.h"
#include "imphoton/lights/sun.h"

namespace imphoton::sun {

namespace {

constexpr uint64_t kChunk = 4096;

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

// Runs sample(i, tally) for i in [0, count) in chunks on all cores, each chunk into its own
// tally, and sums the chunks in order: the same result for any thread count.
template <class Sample>
ReceiverTally tallyInChunks(size_t nBins, uint64_t count, const Sample& sample) {
    const uint64_t nChunks = (count + kChunk - 1) / kChunk;
    std::vector<ReceiverTally> chunks(nChunks);
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, nChunks, 1), [&](const auto& r) {
        for (uint64_t c = r.begin(); c < r.end(); ++c) {
            ReceiverTally& t = chunks[c];
            t.flux.assign(nBins, 0.0);
            t.flux2.assign(nBins, 0.0);
            const uint64_t end = std::min(count, (c + 1) * kChunk);
            t.photons = end - c * kChunk;
            for (uint64_t i = c * kChunk; i < end; ++i) sample(i, t);
        }
    });
    ReceiverTally out;
    for (const ReceiverTally& c : chunks) out.add(c);
    if (out.flux.empty()) out.flux.assign(nBins, 0.0), out.flux2.assign(nBins, 0.0);
    return out;
}

void deposit(ReceiverTally& t, int bin, double flux) {
    t.flux[bin] += flux;
    t.flux2[bin] += flux * flux;
    t.hits += flux > 0;
}

// The per-photon standard error of a mean of n photons' X: sqrt((E[X²] - E[X]²) / n).
double stdErrOfMean(double sum, double sum2, double n) {
    return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)) / n);
}

}  // namespace

void ReceiverTally::add(const ReceiverTally& o) {
    if (flux.empty()) {
        *this = o;
        return;
    }
    for (size_t b = 0; b < flux.size(); ++b) flux[b] += o.flux[b], flux2[b] += o.flux2[b];
    photons += o.photons;
    hits += o.hits;
}

std::string ReceiverTally::bytes() const {
    std::string b;
    const auto put = [&b](const void* p, size_t n) { b.append(static_cast<const char*>(p), n); };
    const uint64_t n = flux.size();
    put(&n, sizeof n);
    put(&photons, sizeof photons);
    put(&hits, sizeof hits);
    put(flux.data(), n * sizeof(double));
    put(flux2.data(), n * sizeof(double));
    return b;
}

ReceiverTally ReceiverTally::fromBytes(const std::string& b) {
    ReceiverTally t;
    uint64_t n = 0;
    constexpr size_t kHead = 3 * sizeof(uint64_t);
    if (b.size() >= sizeof n) std::memcpy(&n, b.data(), sizeof n);
    if (b.size() < kHead || (b.size() - kHead) / (2 * sizeof(double)) != n ||
        (b.size() - kHead) % (2 * sizeof(double)) != 0)
        throw std::logic_error("a receiver tally between ranks is damaged");
    std::memcpy(&t.photons, b.data() + sizeof n, sizeof t.photons);
    std::memcpy(&t.hits, b.data() + 2 * sizeof n, sizeof t.hits);
    t.flux.resize(n);
    t.flux2.resize(n);
    std::memcpy(t.flux.data(), b.data() + kHead, n * sizeof(double));
    std::memcpy(t.flux2.data(), b.data() + kHead + n * sizeof(double), n * sizeof(double));
    return t;
}

ReceiverLoad ReceiverTally::load(const Receiver& rx) const {
    // Each photon deposits in one bin at most, so a bin's and the whole receiver's estimates
    // are means over all photons of X = its flux over the area (0 where it missed).
    ReceiverLoad out;
    out.photons = photons;
    out.hits = hits;
    const size_t nBins = static_cast<size_t>(rx.binsU) * rx.binsV;
    out.bins.assign(nBins, 0.0);
    out.binStdErr.assign(nBins, 0.0);
    if (photons == 0 || flux.size() != nBins) return out;
    const double n = static_cast<double>(photons), a = rx.binArea();
    double total = 0, total2 = 0;
    for (size_t b = 0; b < nBins; ++b) {
        total += flux[b];
        total2 += flux2[b];
        out.bins[b] = flux[b] / (n * a);
        out.binStdErr[b] = stdErrOfMean(flux[b], flux2[b], n) / a;
        if (out.bins[b] > out.peak) {
            out.peak = out.bins[b];
            out.peakStdErr = out.binStdErr[b];
            out.peakBinU = static_cast<int>(b % rx.binsU);
            out.peakBinV = static_cast<int>(b / rx.binsU);
        }
    }
    out.mean = total / (n * rx.area());
    out.meanStdErr = stdErrOfMean(total, total2, n) / rx.area();
    return out;
}

ReceiverTally traceSunOnReceiver(const Scene& scene, const Receiver& rx, const Aim& aim, Vec3 toSun,
                                 const LoadSettings& s, uint64_t stream, uint64_t first,
                                 uint64_t count) {
    const SunLight sun = SunLight::make(toSun, Rgb(1.f), s.angularDiameterDeg);
    const size_t nBins = static_cast<size_t>(rx.binsU) * rx.binsV;
    return tallyInChunks(nBins, count, [&](uint64_t i, ReceiverTally& t) {
        Pcg32 rng = Pcg32::forPath(s.seed, stream, kCausticStreamOffset + first + i);
        const Vec2 u1{rng.uniform(), rng.uniform()}, u2{rng.uniform(), rng.uniform()};
        const auto es = sun.sampleLe(u1, u2, rng, aim.centre, aim.radius);
        if (!es) return;
        const EmittedPath path{startOutside(es->ray, scene.center(), scene.radius()), es->weight,
                               true};
        uint64_t rays = 0;
        walkLightPath(
            scene, path, rng, s.maxDepth, nullptr, &rays,
            [&](const SurfaceHit& hit, const SurfaceBsdf& bsdf, Vec3 d, const Rgb& beta, int) {
                if (bsdf.isDelta()) return LightWalk::Scatter;
                if (const int b = binOf(rx, hit, d); b >= 0) deposit(t, b, beta.luminance());
                return LightWalk::Stop;
            });
    });
}

ReceiverTally traceSunOnReceiverByPathTracing(const Scene& scene, const Receiver& rx, Vec3 toSun,
                                              const LoadSettings& s, uint64_t stream,
                                              uint64_t first, uint64_t count) {
    const SunLight sun = SunLight::make(toSun, Rgb(1.f), s.angularDiameterDeg);
    const Vec3 front = cross(rx.axisU, rx.axisV);
    const Frame frame{rx.axisU, rx.axisV, front};
    const double area = rx.area();
    const size_t nBins = static_cast<size_t>(rx.binsU) * rx.binsV;
    return tallyInChunks(nBins, count, [&](uint64_t i, ReceiverTally& t) {
        Pcg32 rng = Pcg32::forPath(s.seed, stream, first + i);
        const float u = rng.uniform(), v = rng.uniform();
        const Vec3 p =
            rx.centre + rx.axisU * ((2 * u - 1) * rx.halfU) + rx.axisV * ((2 * v - 1) * rx.halfV);
        // The surface point itself, with its error bound, for the offset ray.
        SurfaceHit hit;
        if (!scene.intersect(Ray{p + front * 1e-3f, -front}, &hit) || hit.materialId != rx.material)
            return;
        const int b = binOf(rx, hit, -front);
        if (b < 0) return;
        Ray ray = scene.spawnRay(
            hit, frame.toWorld(sampleCosineHemisphere({rng.uniform(), rng.uniform()})));
        CameraPathState st;
        for (int depth = 0; depth < s.maxDepth; ++depth) {
            if (!scene.intersect(ray, &hit)) {
                // Radiance times pi, times the area over a bin's: see ReceiverTally.
                deposit(t, b,
                        double{(st.beta * sun.Le(ray.d)).luminance()} * std::numbers::pi * area);
                return;
            }
            const Material& mat = scene.material(hit.materialId);
            const SurfaceBsdf bsdf{mat.bsdfAt(hit.uv), Frame::fromNormal(hit.ns)};
            if (!bsdf.isDelta()) return;
            const auto next = st.scatter(scene, hit, bsdf, -ray.d, rng);
            if (!next) return;
            ray = *next;
        }
    });
}

ReceiverLoad sunOnReceiver(const Scene& scene, const Receiver& rx, const Aim& aim, Vec3 toSun,
                           const LoadSettings& s, uint64_t stream) {
    return traceSunOnReceiver(scene, rx, aim, toSun, s, stream, 0, s.photons).load(rx);
}

}  // namespace imphoton::sun
