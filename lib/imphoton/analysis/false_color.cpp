#include "imphoton/analysis/false_color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "imphoton/core/error.h"

namespace imphoton::analysis {

namespace {

void text(cv::Mat& m, const std::string& s, cv::Point at, double scale = 0.4) {
    cv::putText(m, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// The picture (its top-left w x h part) framed by ticks, tick labels, axis labels and a title.
cv::Mat withAxes(const cv::Mat& pic, int w, int h, const PlotAxes& a) {
    if (!(a.xMax > a.xMin && a.yMax > a.yMin && a.xTick > 0 && a.yTick > 0))
        throw InputError("falsecolor: bad axes");
    const int left = 58, top = 26, bottom = 42;
    cv::Mat out(pic.rows + top + bottom, pic.cols + left, CV_8UC3, cv::Scalar(255, 255, 255));
    pic.copyTo(out(cv::Rect(left, top, pic.cols, pic.rows)));
    cv::rectangle(out, {left - 1, top - 1}, {left + w, top + h}, cv::Scalar(0, 0, 0), 1);
    char b[32];
    for (double x = a.xMin; x <= a.xMax + 1e-9 * (a.xMax - a.xMin); x += a.xTick) {
        const int px = left + static_cast<int>(std::lround((x - a.xMin) / (a.xMax - a.xMin) * w));
        cv::line(out, {px, top + h}, {px, top + h + 4}, cv::Scalar(0, 0, 0), 1);
        std::snprintf(b, sizeof b, "%g", x);
        text(out, b, {px - 8, top + h + 16}, 0.35);
    }
    for (double y = a.yMin; y <= a.yMax + 1e-9 * (a.yMax - a.yMin); y += a.yTick) {
        const int py =
            top + h - static_cast<int>(std::lround((y - a.yMin) / (a.yMax - a.yMin) * h));
        cv::line(out, {left - 5, py}, {left - 1, py}, cv::Scalar(0, 0, 0), 1);
        std::snprintf(b, sizeof b, "%g", y);
        text(out, b, {left - 30, py + 4}, 0.35);
    }
    text(out, a.xLabel, {left, top + h + 34});
    text(out, a.title, {left, 17}, 0.45);
    // The y label, written sideways.
    cv::Mat label(16, std::max(8, 8 * static_cast<int>(a.yLabel.size())), CV_8UC3,
                  cv::Scalar(255, 255, 255));
    text(label, a.yLabel, {0, 12}, 0.4);
    cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int lh = std::min(label.rows, out.rows - top);
    label(cv::Rect(0, label.rows - lh, label.cols, lh))
        .copyTo(out(cv::Rect(2, top, label.cols, lh)));
    return out;
}

cv::Mat renderFalseColor(const LuminanceImage& img, const FalseColorOptions& opt) {
    const size_t n = static_cast<size_t>(img.width) * img.height;
    if (n == 0 || img.Y.size() != n) throw InputError("falsecolor: empty image");
    std::vector<float> sorted;
    sorted.reserve(n);
    for (float v : img.Y)
        if (std::isfinite(v) && v > 0) sorted.push_back(v);
    double hi = opt.maxCdM2;
    if (hi <= 0) {
        if (sorted.empty()) {
            hi = 1;
        } else {
            std::nth_element(sorted.begin(),
                             sorted.begin() + static_cast<ptrdiff_t>(0.995 * (sorted.size() - 1)),
                             sorted.end());
            hi = sorted[static_cast<size_t>(0.995 * (sorted.size() - 1))];
        }
    }
    double lo = opt.minCdM2 > 0 ? opt.minCdM2 : (opt.logScale ? hi * 1e-4 : 0.0);
    if (!(hi > lo)) throw InputError("falsecolor: the maximum must exceed the minimum");
    if (opt.logScale && !(lo > 0)) throw InputError("falsecolor: a log scale needs a minimum > 0");
    auto toUnit = [&](double v) {
        const double t = opt.logScale ? (std::log10(std::max(v, lo)) - std::log10(lo)) /
                                            (std::log10(hi) - std::log10(lo))
                                      : (v - lo) / (hi - lo);
        return std::clamp(t, 0.0, 1.0);
    };
    cv::Mat grey(img.height, img.width, CV_8U);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float v = img.Y[static_cast<size_t>(y) * img.width + x];
            grey.at<uint8_t>(y, x) = static_cast<uint8_t>(
                std::lround(255.0 * toUnit(std::isfinite(v) ? double{v} : 0.0)));
        }
    cv::Mat colour;
    cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
    if (opt.glare && !opt.glare->sources.empty()) {
        cv::Mat mask(img.height, img.width, CV_8U, cv::Scalar(0));
        for (size_t i = 0; i < n; ++i)
            if (double{img.Y[i]} > opt.glare->thresholdCdM2) mask.data[i] = 255;
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        cv::drawContours(colour, contours, -1, cv::Scalar(255, 255, 255), 1);
    }
    // Legend: a colour bar with tick labels to the right of the image.
    const int barW = 18, labelW = 90, h = std::max(img.height, 160);
    cv::Mat out(h, img.width + barW + labelW + 10, CV_8UC3, cv::Scalar(255, 255, 255));
    colour.copyTo(out(cv::Rect(0, 0, img.width, img.height)));
    const int top = 10, bottom = h - 22, x0 = img.width + 6;
    cv::Mat ramp(bottom - top, 1, CV_8U);
    for (int i = 0; i < ramp.rows; ++i)
        ramp.at<uint8_t>(i, 0) =
            static_cast<uint8_t>(std::lround(255.0 * (1.0 - double(i) / (ramp.rows - 1))));
    cv::Mat rampC;
    cv::applyColorMap(ramp, rampC, cv::COLORMAP_TURBO);
    cv::resize(rampC, rampC, cv::Size(barW, ramp.rows), 0, 0, cv::INTER_NEAREST);
    rampC.copyTo(out(cv::Rect(x0, top, barW, ramp.rows)));
    auto label = [&](double v) {
        const double t = toUnit(v);
        const int y = static_cast<int>(std::lround(bottom - 1 - t * (bottom - top - 1)));
        char b[32];
        std::snprintf(b, sizeof b, "%.3g", v);
        cv::line(out, {x0 + barW, y}, {x0 + barW + 4, y}, cv::Scalar(0, 0, 0), 1);
        cv::putText(out, b, {x0 + barW + 6, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35,
                    cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    };
    if (opt.logScale) {
        for (double d = std::ceil(std::log10(lo)); d <= std::floor(std::log10(hi)); d += 1)
            label(std::pow(10.0, d));
    } else {
        for (int i = 0; i <= 4; ++i) label(lo + (hi - lo) * i / 4.0);
    }
    cv::putText(out, opt.unit, {x0, h - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    return opt.axes ? withAxes(out, img.width, img.height, *opt.axes) : out;
}

}  // namespace

ImageRgb8 falseColorImage(const LuminanceImage& img, const FalseColorOptions& opt) {
    const cv::Mat bgr = renderFalseColor(img, opt);
    ImageRgb8 out;
    out.width = bgr.cols;
    out.height = bgr.rows;
    out.rgb.resize(static_cast<size_t>(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
            uint8_t* o = &out.rgb[(static_cast<size_t>(y) * out.width + x) * 3];
            o[0] = c[2], o[1] = c[1], o[2] = c[0];
        }
    return out;
}

}  // namespace imphoton::analysis
