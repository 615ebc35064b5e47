#include "imphoton/hud/symbols.h"

#include <opencv2/imgproc.hpp>
#include <vector>

#include "imphoton/core/error.h"

namespace imphoton::hud {

ImageRgb drawSymbols(const std::string& name, int width, int height) {
    cv::Mat m(height, width, CV_8UC1, cv::Scalar(0));
    if (name == "full-white") {
        m.setTo(255);
    } else if (name == "full-black") {
    } else if (name == "speed-arrow") {
        // Strokes are thick (about 1/8 of the height) so that the symbol has an interior of
        // several pixels at the driver's view resolution: contrast is measured there.
        const double h = height;
        const int stroke = std::max(2, static_cast<int>(h / 8));
        const double scale = h / 40.0;  // Hershey simplex digits are ~22 units tall per scale
        cv::putText(m, "50", cv::Point(static_cast<int>(0.08 * width), static_cast<int>(0.72 * h)),
                    cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255), stroke, cv::LINE_8);
        // Turn arrow on the right: a bar up, then right, with a filled head.
        const double x0 = 0.62 * width, yb = 0.85 * h, yt = 0.35 * h, bar = 0.16 * h;
        const double xh = 0.80 * width, headLen = 0.16 * width, headHalf = 0.26 * h;
        std::vector<cv::Point> arrow = {
            {static_cast<int>(x0), static_cast<int>(yb)},
            {static_cast<int>(x0 + bar), static_cast<int>(yb)},
            {static_cast<int>(x0 + bar), static_cast<int>(yt + bar)},
            {static_cast<int>(xh), static_cast<int>(yt + bar)},
            {static_cast<int>(xh), static_cast<int>(yt + bar / 2 + headHalf)},
            {static_cast<int>(xh + headLen), static_cast<int>(yt + bar / 2)},
            {static_cast<int>(xh), static_cast<int>(yt + bar / 2 - headHalf)},
            {static_cast<int>(xh), static_cast<int>(yt)},
            {static_cast<int>(x0), static_cast<int>(yt)},
        };
        cv::fillPoly(m, std::vector<std::vector<cv::Point>>{arrow}, cv::Scalar(255), cv::LINE_8);
    } else {
        throw InputError("unknown symbols '" + name +
                         "' (expected speed-arrow, full-white or full-black)");
    }
    ImageRgb img;
    img.width = width;
    img.height = height;
    img.pixels.resize(static_cast<size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            img.pixels[static_cast<size_t>(y) * width + x] = Rgb(m.at<uint8_t>(y, x) ? 1.f : 0.f);
    return img;
}

ImageRgb mirrored(const ImageRgb& img) {
    ImageRgb out = img;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            out.pixels[static_cast<size_t>(y) * img.width + x] = img.at(img.width - 1 - x, y);
    return out;
}

}  // namespace imphoton::hud
