#include "imphoton/analysis/segmentation.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "imphoton/core/error.h"

namespace imphoton::analysis {

Segmentation segmentTarget(const LuminanceImage& img, int ringPx,
                           const std::vector<uint8_t>* region) {
    const size_t n = static_cast<size_t>(img.width) * img.height;
    if (n == 0 || img.Y.size() != n) throw InputError("segmentation: empty image");
    if (region && region->size() != n)
        throw InputError("segmentation: the region mask's size differs from the image's");
    // Log luminance mapped to 8 bits over the range found in the region.
    double lo = 1e300, hi = -1e300;
    for (size_t i = 0; i < n; ++i) {
        if (region && !(*region)[i]) continue;
        const double v = std::log10(std::max(1e-9, double{img.Y[i]}));
        lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (lo > hi) throw InputError("segmentation: the region is empty");
    if (hi - lo < 1e-6) throw InputError("segmentation: the image is uniform, no target to find");
    cv::Mat g(img.height, img.width, CV_8U, cv::Scalar(0));
    for (size_t i = 0; i < n; ++i) {
        if (region && !(*region)[i]) continue;
        const double v = std::log10(std::max(1e-9, double{img.Y[i]}));
        g.data[i] = static_cast<uint8_t>(std::lround(1 + 254 * (v - lo) / (hi - lo)));
    }
    cv::Mat t;
    const double th = cv::threshold(g, t, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    cv::morphologyEx(t, t, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::Mat near, far;
    cv::dilate(t, near, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::dilate(t, far, cv::getStructuringElement(cv::MORPH_RECT, {2 * ringPx + 3, 2 * ringPx + 3}));
    Segmentation s;
    s.target.resize(n);
    s.background.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const bool in = !region || (*region)[i];
        s.target[i] = in && t.data[i];
        s.background[i] = in && far.data[i] && !near.data[i];
    }
    s.thresholdCdM2 = std::pow(10.0, lo + (th - 1) / 254.0 * (hi - lo));
    return s;
}

}  // namespace imphoton::analysis
