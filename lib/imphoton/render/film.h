#pragma once
// Accumulates phase images. Phases are independent estimates, so per pixel the film keeps
// the running mean of RGB and Welford's running mean and M2 of luminance over phases:
// the standard error of the mean follows as sqrt(M2 / (P (P - 1))), and the error bar the
// film reports is that widened for few phases by Student's t (core/student_t.h,
// meanErrorBar), so that two of it hold the truth 95 % of the time from the second phase on.
// For the photon methods it keeps the running mean of the phases' bias estimates per pixel
// (PhaseImage::bias) and, per block of kBiasBlock x kBiasBlock pixels, the running mean and M2
// of the block's bias: the image's bias figure is the blocks' RMS with their noise taken out.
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
    /// The bias accumulators: empty unless a phase brought a bias estimate. Per pixel the
    /// mean; per block (row-major, blocks() of them) the mean and M2 of the block's sum.
    const std::vector<double>& meanBiases() const { return m_meanB; }
    const std::vector<double>& blockMeanBiases() const { return m_blockMeanB; }
    const std::vector<double>& blockM2Biases() const { return m_blockM2B; }
    /// Rebuilds a film from accumulators as returned above (bias ones may be empty); throws
    /// InputError on size errors.
    static Film fromAccumulators(int width, int height, std::vector<uint8_t> view, int phases,
                                 std::vector<double> sumRgb, std::vector<double> meanY,
                                 std::vector<double> m2Y, std::vector<double> meanBias = {},
                                 std::vector<double> blockMeanBias = {},
                                 std::vector<double> blockM2Bias = {});

    /// Pixels per side of the blocks the image's bias figure is taken over (relativeBias).
    static constexpr int kBiasBlock = 4;
    /// Blocks of an image of that size, and of this film.
    static size_t blocksOf(int width, int height);
    size_t blocks() const { return blocksOf(m_width, m_height); }

    int width() const { return m_width; }
    int height() const { return m_height; }
    int phases() const { return m_phases; }
    bool hasView(size_t i) const { return m_view[i] != 0; }

    Rgb mean(size_t i) const;
    /// Luminance mean (cd/m²) and its error bar (meanErrorBar: the standard error times
    /// errorBarFactor(P), at least the float floor); +inf before 2 phases.
    double meanY(size_t i) const { return m_meanY[i]; }
    double stdErrY(size_t i) const;

    /// Whether the phases brought bias estimates (pm, cpim).
    bool hasBias() const { return !m_meanB.empty(); }
    /// Mean of the phases' bias estimates of pixel i's luminance (cd/m², signed), 0 without.
    double meanBiasY(size_t i) const { return hasBias() ? m_meanB[i] : 0.0; }

    /// Image noise: RMS over pixels that carry light of the error bar / max(mean, floor), with
    /// floor = 1% of the mean image luminance so that near-black pixels do not dominate
    /// (docs/architecture.md, "Error").
    double relativeError() const;
    /// Image bias, relative as relativeError(): the RMS over kBiasBlock² blocks (weighted by
    /// their light-carrying pixels) of a block's mean bias estimate B over its luminance
    /// (the pixels' max(mean, floor) summed), with the estimate's own noise taken out:
    /// E[B²] = bias² + se_B², so mean((B² - se_B²) / Y²), at least 0, under the root, with
    /// se_B² from the phases' spread of the block sums (neighbouring pixels share photons, so
    /// their noise is correlated). One pixel's bias estimate is mostly noise; a block's much
    /// less, and edge bias spans several pixels. 0 without bias estimates, +inf before 2
    /// phases.
    double relativeBias() const;
    /// The image's error, noise and bias: sqrt(relativeError² + relativeBias²).
    double totalRelativeError() const;
    /// Fraction of light-carrying pixels whose relative error bar (noise) exceeds `target`.
    double fractionAbove(double target) const;
    double meanImageLuminance() const;

  private:
    int m_width = 0, m_height = 0, m_phases = 0;
    std::vector<uint8_t> m_view;
    std::vector<double> m_sumRgb;  // 3 per pixel
    std::vector<double> m_meanY, m_m2Y;
    // Empty until a phase brings a bias estimate: per pixel, then per block.
    std::vector<double> m_meanB, m_blockMeanB, m_blockM2B;
    size_t blockOf(size_t pixel) const;
    void startBias();  // the bias accumulators at zero, as if every phase so far had no bias
};

}  // namespace imphoton
