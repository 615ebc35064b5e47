#pragma once
// Accumulates phase images. Phases are independent estimates, so per pixel the film keeps
// the running mean of RGB and Welford's running mean and M2 of luminance over phases:
// the standard error of the mean follows as sqrt(M2 / (P (P - 1))).
#include <cstdint>
#include <vector>

#include "imphoton/core/rgb.h"
#include "imphoton/integrators/integrator.h"

namespace imphoton {

class Film {
  public:
    Film() = default;
    /// `view` marks the pixels that see the scene (false outside a fisheye circle).
    Film(int width, int height, std::vector<uint8_t> view);

    void addPhase(const PhaseImage& img);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int phases() const { return m_phases; }
    bool hasView(size_t i) const { return m_view[i] != 0; }

    Rgb mean(size_t i) const;
    /// Luminance mean (cd/m²) and its standard error; the error is +inf before 2 phases.
    double meanY(size_t i) const { return m_meanY[i]; }
    double stdErrY(size_t i) const;

    /// Image error: RMS over pixels that carry light of SE / max(mean, floor), with floor =
    /// 1% of the mean image luminance so that near-black pixels do not dominate
    /// (ALGORITHMS.md §3.1). A noise-only estimate: photon-map bias is not in it.
    double relativeError() const;
    /// Fraction of light-carrying pixels whose relative error exceeds `target`.
    double fractionAbove(double target) const;
    double meanImageLuminance() const;

  private:
    int m_width = 0, m_height = 0, m_phases = 0;
    std::vector<uint8_t> m_view;
    std::vector<double> m_sumRgb;  // 3 per pixel
    std::vector<double> m_meanY, m_m2Y;
};

}  // namespace imphoton
