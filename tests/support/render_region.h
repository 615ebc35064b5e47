#pragma once
// A rendered pixel region's mean over the run and its standard error from the per-phase
// means: the tolerance of the tests that compare methods or check a closed form.
#include <cmath>
#include <vector>

#include "imphoton/core/student_t.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"

namespace imphoton::test {

struct RegionResult {
    double mean = 0, se = 0;
    double firstError = 0, lastError = 0;  ///< the film's standard error after 4 and at the end
    RenderResult render;
};

// Mean of the pixels' luminance over the run and its standard error from the per-phase means.
inline RegionResult renderPixels(const Scene& scene, const RenderSettings& s,
                                 const std::vector<size_t>& pixels) {
    std::vector<double> perPhase;
    double last = 0;
    RegionResult out;
    out.render = render(scene, s, nullptr, [&](const RenderResult& r, const RenderSettings&) {
        double sum = 0;
        for (size_t i : pixels) sum += r.film.meanY(i);
        const double cumulative = sum / static_cast<double>(pixels.size());
        const int p = r.film.phases();
        perPhase.push_back(p * cumulative - (p - 1) * last);
        last = cumulative;
        // The standard errors behind the error bars (less Student's widening, which alone
        // would make the bar fall from phase 4 to the end).
        if (p == 4) out.firstError = r.film.relativeError() / errorBarFactor(4);
    });
    const double n = static_cast<double>(perPhase.size());
    for (double v : perPhase) out.mean += v / n;
    double ss = 0;
    for (double v : perPhase) ss += (v - out.mean) * (v - out.mean);
    out.se = std::sqrt(ss / (n - 1) / n);
    out.lastError = out.render.film.relativeError() / errorBarFactor(out.render.film.phases());
    return out;
}

// The same for the pixel rectangle [x0, x1) x [y0, y1) (-1: to the image's edge).
inline RegionResult renderRegion(const SceneDescription& d, const char* method, int phases, int spp,
                                 int x0 = 0, int x1 = -1, int y0 = 0, int y1 = -1,
                                 int maxDepth = 16384, int lightPathsPerSample = 1,
                                 LightGuide guide = LightGuide::Auto) {
    auto scene = Scene::build(d);
    const int w = d.camera.width;
    if (x1 < 0) x1 = w;
    if (y1 < 0) y1 = d.camera.height;
    RenderSettings s;
    s.method = method;
    s.phases = phases;
    s.samplesPerPhase = spp;
    s.maxDepth = maxDepth;
    s.photon.guideLightPaths = guide;
    // Light paths fixed at the camera samples: the phase count then sets the test's length
    // (the balance would give the furnace up to 16 times more of its 1000-bounce paths).
    s.photon.lightPathsPerPhase =
        static_cast<uint64_t>(w) * d.camera.height * spp * lightPathsPerSample;
    std::vector<size_t> pixels;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) pixels.push_back(static_cast<size_t>(y) * w + x);
    return renderPixels(*scene, s, pixels);
}

}  // namespace imphoton::test
