#pragma once
// Accumulates phase images. Phases are independent estimates, so per pixel the film keeps
// the running mean of RGB and Welford's running mean and M2 of luminance over phases:
// the standard error of the mean follows as sqrt(M2 / (P (P - 1))), and the error bar the
// film reports is that widened for few phases by Student's t (core/student_t.h,
// meanErrorBar), so that two of it hold the truth 95 % of the time from the second phase on.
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
    /// Adds the phases of another film of the same size (Chan et al.'s pairwise update of
    /// mean and M2): the result is the film of all phases of both, up to rounding.
    /// Throws InputError when the sizes or view masks differ.
    void merge(const Film& other);

    /// The raw accumulators, for sending a film between processes.
    const std::vector<uint8_t>& viewMask() const { return m_view; }
    const std::vector<double>& sumRgb() const { return m_sumRgb; }
    const std::vector<double>& meanYs() const { return m_meanY; }
    const std::vector<double>& m2Ys() const { return m_m2Y; }
    /// Rebuilds a film from accumulators as returned above; throws InputError on size errors.
    static Film fromAccumulators(int width, int height, std::vector<uint8_t> view, int phases,
                                 std::vector<double> sumRgb, std::vector<double> meanY,
                                 std::vector<double> m2Y);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int phases() const { return m_phases; }
    bool hasView(size_t i) const { return m_view[i] != 0; }

    Rgb mean(size_t i) const;
    /// Luminance mean (cd/m²) and its error bar (meanErrorBar: the standard error times
    /// errorBarFactor(P), at least the float floor); +inf before 2 phases.
    double meanY(size_t i) const { return m_meanY[i]; }
    double stdErrY(size_t i) const;

    /// Image error: RMS over pixels that carry light of SE / max(mean, floor), with floor =
    /// 1% of the mean image luminance so that near-black pixels do not dominate
    /// (docs/architecture.md, "Error"). A noise-only estimate: photon-map bias is not in it.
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
