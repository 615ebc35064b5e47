#include "imphoton/integrators/first_vertex_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "imphoton/maps/oct.h"

namespace imphoton {

namespace {

Rgb divideBy(const Rgb& v, const Rgb& m) {
    auto q = [](float a, float b) { return b > 0.f ? a / b : 0.f; };
    return {q(v.r, m.r), q(v.g, m.g), q(v.b, m.b)};
}

// What a neighbour test reads, packed: 24 bytes per sample, in pixel order.
struct Key {
    Vec3 p, n;
};

// A sample's after-bounce light per unit of throughput x albedo, with the channels in which
// it says anything (a zero throughput x albedo says nothing about that channel's light).
// The luminances of the parts (for the quarters only) are divided by the luminance of the
// throughput x albedo: exact for grey albedo, close enough for a variance estimate otherwise.
struct Demodulated {
    Rgb total, valid;
    float cameraLum, lightLum[2], validLum;

    Demodulated& operator+=(const Demodulated& o) {
        total += o.total;
        valid += o.valid;
        cameraLum += o.cameraLum;
        lightLum[0] += o.lightLum[0];
        lightLum[1] += o.lightLum[1];
        validLum += o.validLum;
        return *this;
    }
};

Demodulated demodulate(const FilterSample& s) {
    const Rgb& m = s.modulation;
    const float mLum = m.luminance(), inv = mLum > 0.f ? 1.f / mLum : 0.f;
    Demodulated d;
    d.total = divideBy(s.total, m);
    d.valid = {m.r > 0.f ? 1.f : 0.f, m.g > 0.f ? 1.f : 0.f, m.b > 0.f ? 1.f : 0.f};
    d.validLum = mLum > 0.f ? 1.f : 0.f;
    d.cameraLum = s.cameraLum * inv;
    for (int l = 0; l < 2; ++l) d.lightLum[l] = s.lightLum[l] * inv;
    return d;
}

// The samples of one parity in pixel order, merged into groups: the samples of a pixel that
// pass the neighbour test with the pixel's first sample of a group are one candidate (their
// sums add; the group stands at that first sample's place). Halves the candidates and the
// queries at 4 samples per pixel; below a footprint's radius no two samples merge.
struct Half {
    std::vector<Key> keys;            // per group
    std::vector<float> radius;        // per group: its first sample's
    std::vector<Demodulated> values;  // per group: sums over its samples
    std::vector<uint32_t> start;      // per pixel: its groups [start[p], start[p + 1])
};

bool neighbours(const Key& a, const Key& b, float r2) {
    // Within the radius, on the same side of the same surface.
    return lengthSquared(a.p - b.p) < r2 && dot(a.n, b.n) >= 0.9f;
}

}  // namespace

FilterCounts filterFirstVertices(const std::vector<FilterSample>& samples, float footprints,
                                 float invSpp, PhaseImage& out, QuarterSplit& quarters) {
    FilterCounts counts;
    counts.samples = samples.size();
    if (samples.empty()) return counts;
    const int w = out.width, h = out.height;
    const size_t nPixels = static_cast<size_t>(w) * h;

    // A sample is filtered with the samples of its own parity only (see the header).
    Half halves[2];
    std::vector<uint32_t> groupOf(samples.size());
    for (Half& hf : halves) hf.start.assign(nPixels + 1, 0);
    uint32_t pixelBegin[2] = {0, 0};  // first group of the current pixel, per half
    size_t lastPixel = SIZE_MAX;
    for (uint32_t i = 0; i < samples.size(); ++i) {
        const FilterSample& s = samples[i];
        const size_t pixel = s.pixel & ~kSampleParityBit;
        if (pixel != lastPixel) {
            for (int c = 0; c < 2; ++c)
                pixelBegin[c] = static_cast<uint32_t>(halves[c].keys.size());
            lastPixel = pixel;
        }
        Half& hf = halves[s.pixel >> 31];
        const Key k{s.p, decodeOct(s.nOct)};
        uint32_t g = pixelBegin[s.pixel >> 31];
        while (g < hf.keys.size() && !neighbours(hf.keys[g], k, hf.radius[g] * hf.radius[g])) ++g;
        if (g == hf.keys.size()) {
            hf.keys.push_back(k);
            hf.radius.push_back(s.radius);
            hf.values.push_back(Demodulated{});
            ++hf.start[pixel + 1];
        }
        hf.values[g] += demodulate(s);
        groupOf[i] = g;
    }
    for (Half& hf : halves)
        for (size_t p = 1; p <= nPixels; ++p) hf.start[p] += hf.start[p - 1];

    // Candidates come from a window of pixels around the sample's own, a few contiguous runs
    // of memory. The window reaches as far as the largest radius spans in pixels (a radius
    // is `footprints` pixel footprints at x_1's distance); a sample seen through a lens may
    // have world-space neighbours outside it, and is filtered less.
    const int reach = std::max(1, static_cast<int>(std::ceil(footprints)));
    std::vector<Demodulated> sums[2];
    for (int c = 0; c < 2; ++c) sums[c].resize(halves[c].keys.size());
    std::vector<uint32_t> candidates(static_cast<size_t>(h), 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y) {
            uint32_t tested = 0;
            const int y0 = std::max(0, y - reach), y1 = std::min(h - 1, y + reach);
            for (int c = 0; c < 2; ++c) {
                const Half& hf = halves[c];
                for (int x = 0; x < w; ++x) {
                    const size_t pix = static_cast<size_t>(y) * w + x;
                    const int x0 = std::max(0, x - reach), x1 = std::min(w - 1, x + reach);
                    for (uint32_t g = hf.start[pix]; g < hf.start[pix + 1]; ++g) {
                        const Key kg = hf.keys[g];
                        const float r2 = hf.radius[g] * hf.radius[g];
                        Demodulated acc{};
                        for (int yy = y0; yy <= y1; ++yy) {
                            const size_t row = static_cast<size_t>(yy) * w;
                            const uint32_t j0 = hf.start[row + x0], j1 = hf.start[row + x1 + 1];
                            for (uint32_t j = j0; j < j1; ++j)
                                if (neighbours(hf.keys[j], kg, r2)) acc += hf.values[j];
                            tested += j1 - j0;
                        }
                        sums[c][g] = acc;
                    }
                }
            }
            candidates[static_cast<size_t>(y)] = tested;
        }
    });
    for (uint32_t c : candidates) counts.candidates += c;

    for (size_t i = 0; i < samples.size(); ++i) {
        const FilterSample& s = samples[i];
        const Demodulated& a = sums[s.pixel >> 31][groupOf[i]];
        // A group is its own neighbour: where a sample's modulation is zero, so is its share.
        const Rgb total = a.total * divideBy(s.modulation, a.valid);
        const float wLum = a.validLum > 0.f ? s.modulation.luminance() / a.validLum : 0.f;
        if (!total.isFinite()) continue;
        const size_t pixel = s.pixel & ~kSampleParityBit;
        const int half = static_cast<int>(s.pixel >> 31);
        out.pixels[pixel] += total * invSpp;
        quarters.addCameraTerm(pixel, half, double{a.cameraLum * wLum * invSpp});
        for (int l = 0; l < 2; ++l)
            quarters.addLightTerm(pixel, half, l, double{a.lightLum[l] * wLum * invSpp});
    }
    return counts;
}

}  // namespace imphoton
