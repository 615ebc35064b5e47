#include "imphoton/io/png.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "imphoton/core/error.h"

namespace imphoton::io {

ImageRgb readImage(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
    cv::Mat m = cv::imread(path, cv::IMREAD_COLOR | cv::IMREAD_ANYDEPTH);
    if (m.empty()) throw InputError(path + ": not a readable image (PNG, JPEG or TIFF expected)");
    cv::Mat f;
    const double scale =
        m.depth() == CV_16U ? 1.0 / 65535.0 : (m.depth() == CV_8U ? 1.0 / 255.0 : 1.0);
    m.convertTo(f, CV_32FC3, scale);
    ImageRgb img;
    img.width = f.cols;
    img.height = f.rows;
    img.pixels.resize(static_cast<size_t>(f.cols) * f.rows);
    for (int y = 0; y < f.rows; ++y)
        for (int x = 0; x < f.cols; ++x) {
            const cv::Vec3f bgr = f.at<cv::Vec3f>(y, x);
            img.pixels[static_cast<size_t>(y) * f.cols + x] =
                Rgb(srgbToLinear(bgr[2]), srgbToLinear(bgr[1]), srgbToLinear(bgr[0]));
        }
    return img;
}

Mask readMask(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw InputError(path + ": not a readable image (a PNG mask expected)");
    Mask k;
    k.width = m.cols;
    k.height = m.rows;
    k.inside.resize(static_cast<size_t>(m.cols) * m.rows);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x)
            k.inside[static_cast<size_t>(y) * m.cols + x] = m.at<uint8_t>(y, x) > 0;
    return k;
}

void writePreviewPng(const std::string& path, const Film& film) {
    const int w = film.width(), h = film.height();
    double logSum = 0;
    size_t n = 0;
    for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i) {
        if (!film.hasView(i)) continue;
        logSum += std::log(1e-4 + std::max(0.0, film.meanY(i)));
        ++n;
    }
    const double key = n ? std::exp(logSum / static_cast<double>(n)) : 1.0;
    const float exposure = static_cast<float>(0.18 / std::max(key, 1e-12));
    cv::Mat out(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            const Rgb c = film.mean(i) * exposure;
            const float Y = std::max(0.f, c.luminance());
            const Rgb t = Y > 0.f ? c * (1.f / (1.f + Y)) : Rgb();
            auto enc = [](float v) {
                return static_cast<uint8_t>(std::lround(255.f * linearToSrgb(clamp(v, 0.f, 1.f))));
            };
            out.at<cv::Vec3b>(y, x) = cv::Vec3b(enc(t.b), enc(t.g), enc(t.r));
        }
    if (!cv::imwrite(path, out)) throw std::runtime_error(path + ": cannot write the PNG preview");
}

namespace {
cv::Mat toBgr(const ImageRgb8& img) {
    cv::Mat m(img.height, img.width, CV_8UC3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* c = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
            m.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
        }
    return m;
}
}  // namespace

void writePng(const std::string& path, const ImageRgb8& img, const std::string& what) {
    if (!cv::imwrite(path, toBgr(img)))
        throw std::runtime_error(path + ": cannot write the " + what);
}

std::vector<unsigned char> encodePng(const ImageRgb8& img) {
    std::vector<unsigned char> buf;
    cv::imencode(".png", toBgr(img), buf);
    return buf;
}

void writeImagePng(const std::string& path, const ImageRgb& img) {
    cv::Mat out(img.height, img.width, CV_8UC3);
    auto enc = [](float v) {
        return static_cast<uint8_t>(std::lround(255.f * linearToSrgb(clamp(v, 0.f, 1.f))));
    };
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Rgb c = img.at(x, y);
            out.at<cv::Vec3b>(y, x) = cv::Vec3b(enc(c.b), enc(c.g), enc(c.r));
        }
    if (!cv::imwrite(path, out)) throw std::runtime_error(path + ": cannot write the PNG");
}

}  // namespace imphoton::io
