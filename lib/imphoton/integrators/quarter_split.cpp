#include "imphoton/integrators/quarter_split.h"

#include "imphoton/integrators/camera_pass.h"

namespace imphoton {

QuarterSplit::QuarterSplit(int width, int height, int samplesPerPixel, uint64_t lightPaths,
                           const std::array<double, 2>& pathsInHalf) {
    m_active = samplesPerPixel >= 2 && pathsInHalf[0] > 0 && pathsInHalf[1] > 0;
    if (!m_active) return;
    m_spp = samplesPerPixel;
    m_samples[0] = (samplesPerPixel + 1) / 2;
    m_samples[1] = samplesPerPixel / 2;
    for (int l = 0; l < 2; ++l) m_lightScale[l] = static_cast<double>(lightPaths) / pathsInHalf[l];
    m_q.assign(4 * static_cast<size_t>(width) * height, 0.f);
}

Rgb QuarterSplit::addSample(size_t pixel, int sample, const Rgb& camera, const Rgb light[2]) {
    const Rgb total = camera + light[0] + light[1];
    if (!m_active || !isValidSample(total)) return total;
    float* q = &m_q[4 * pixel + 2 * static_cast<size_t>(sample & 1)];
    const float c = camera.luminance();
    for (int l = 0; l < 2; ++l)
        q[l] += c + static_cast<float>(m_lightScale[l]) * light[l].luminance();
    return total;
}

void QuarterSplit::finishCameraPass() {
    for (size_t i = 0; i < m_q.size(); ++i) m_q[i] /= static_cast<float>(m_samples[(i >> 1) & 1]);
}

void QuarterSplit::addLightTerm(size_t pixel, int cameraHalf, int lightHalf, double luminance) {
    if (!m_active) return;
    // Half the camera samples and half the paths: weights spp / n_c and N_L / n_l.
    m_q[4 * pixel + 2 * static_cast<size_t>(cameraHalf) + lightHalf] +=
        static_cast<float>(m_spp / m_samples[cameraHalf] * m_lightScale[lightHalf] * luminance);
}

void QuarterSplit::addCameraTerm(size_t pixel, int cameraHalf, double luminance) {
    if (!m_active) return;
    const float v = static_cast<float>(m_spp / m_samples[cameraHalf] * luminance);
    m_q[4 * pixel + 2 * static_cast<size_t>(cameraHalf)] += v;
    m_q[4 * pixel + 2 * static_cast<size_t>(cameraHalf) + 1] += v;
}

}  // namespace imphoton
