#pragma once
// The quarter images of PhaseImage::quarters while a photon-method phase is rendered: camera
// samples split by their parity in the pixel, light paths by the parity of their chunk (the
// chunks of even index are appended to the maps first). See render/light_path_balance.h for
// what the quarters are used for.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "imphoton/core/rgb.h"

namespace imphoton {

/// Light paths are traced in chunks of this size: at least 16 chunks, so that both halves of
/// the paths exist at any N_L, at most 4096 paths each.
inline uint64_t lightChunkSize(uint64_t nL) {
    return std::clamp<uint64_t>((nL + 15) / 16, 64, 4096);
}
/// Visits the chunks of a phase's nL light paths in the order the maps take them: the even
/// chunks (the first half of the paths), endOfFirstHalf(), then the odd chunks. Returns the
/// light paths in each half.
template <class Visit, class Between>
std::array<double, 2> forEachChunkByHalf(uint64_t nL, uint64_t chunk, Visit&& visit,
                                         Between&& endOfFirstHalf) {
    std::array<double, 2> paths = {0, 0};
    const uint64_t nChunks = (nL + chunk - 1) / chunk;
    for (uint64_t half = 0; half < 2; ++half) {
        for (uint64_t c = half; c < nChunks; c += 2) {
            visit(c);
            paths[half] += static_cast<double>(std::min(nL, (c + 1) * chunk) - c * chunk);
        }
        if (half == 0) endOfFirstHalf();
    }
    return paths;
}

class QuarterSplit {
  public:
    /// pathsInHalf: light paths in the even and the odd chunks. Inactive (records nothing)
    /// with fewer than 2 samples per pixel or an empty half.
    QuarterSplit(int width, int height, int samplesPerPixel, uint64_t lightPaths,
                 const std::array<double, 2>& pathsInHalf);

    bool active() const { return m_active; }

    /// One camera sample: `camera` found by the camera side alone, light[l] from the light
    /// paths of half l (each with the full estimator's 1 / N_L normalisation). Returns the
    /// sample's value, camera + light[0] + light[1]; records it only if it is valid (the
    /// camera pass drops the others).
    Rgb addSample(size_t pixel, int sample, const Rgb& camera, const Rgb light[2]);
    /// After the camera pass: the per-sample sums become means over each half's samples.
    void finishCameraPass();
    /// A light-side term found after the camera pass (an imphoton's gathered luminance from
    /// half l, normalised by 1 / N_L and weighted 1 / samples per pixel like the image).
    void addLightTerm(size_t pixel, int cameraHalf, int lightHalf, double luminance);
    /// A camera-side term found after the camera pass (a filtered sample's share found by the
    /// camera side alone), normalised like the image: it belongs to both light halves.
    void addCameraTerm(size_t pixel, int cameraHalf, double luminance);
    /// The quarters for PhaseImage (empty when inactive).
    std::vector<float> take() { return m_active ? std::move(m_q) : std::vector<float>(); }

  private:
    bool m_active = false;
    double m_samples[2] = {0, 0};     // camera samples per pixel in each half
    double m_lightScale[2] = {0, 0};  // N_L / paths in the half
    double m_spp = 1;
    std::vector<float> m_q;  // 4 per pixel, Q[c][l] at 2 c + l
};

}  // namespace imphoton
