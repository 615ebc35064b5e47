#include "imphoton/io/figure.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "imphoton/io/markup.h"
#include "imphoton/io/text_file.h"

namespace imphoton::io {

namespace {

std::string rgb(FigureColour c) {
    std::ostringstream s;
    s << "rgb(" << int(c.r) << "," << int(c.g) << "," << int(c.b) << ")";
    return s.str();
}

cv::Scalar bgr(FigureColour c) {
    return {double(c.b), double(c.g), double(c.r)};
}

bool endsWithPng(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return ext == ".png";
}

// OpenCV draws in integer pixels; 4 bits of sub-pixel precision keep thin lines placed.
constexpr int kShift = 4;
cv::Point fixedPoint(double x, double y) {
    return {static_cast<int>(std::lround(x * (1 << kShift))),
            static_cast<int>(std::lround(y * (1 << kShift)))};
}

}  // namespace

std::string figureSvg(const Figure& f) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.width << "\" height=\""
      << f.height << "\" viewBox=\"0 0 " << f.width << " " << f.height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    for (const auto& l : f.segments)
        s << "<line x1=\"" << l.x0 << "\" y1=\"" << l.y0 << "\" x2=\"" << l.x1 << "\" y2=\"" << l.y1
          << "\" stroke=\"" << rgb(l.colour) << "\" stroke-width=\"" << l.strokeWidth
          << "\" stroke-linecap=\"round\"/>\n";
    for (const auto& d : f.dots)
        s << "<circle cx=\"" << d.x << "\" cy=\"" << d.y << "\" r=\"" << d.radius << "\" fill=\""
          << rgb(d.colour) << "\"/>\n";
    for (const auto& t : f.labels)
        s << "<text x=\"" << t.x << "\" y=\"" << t.y << "\" font-family=\"sans-serif\" font-size=\""
          << t.size << "\" fill=\"" << rgb(t.colour) << "\">" << escapeMarkup(t.text)
          << "</text>\n";
    s << "</svg>\n";
    return s.str();
}

void writeFigure(const std::string& path, const Figure& f) {
    if (!endsWithPng(path)) {
        writeTextFileAtomically(path, figureSvg(f), "figure");
        return;
    }
    cv::Mat m(f.height, f.width, CV_8UC3, cv::Scalar(255, 255, 255));
    for (const auto& l : f.segments)
        cv::line(m, fixedPoint(l.x0, l.y0), fixedPoint(l.x1, l.y1), bgr(l.colour),
                 std::max(1, static_cast<int>(std::lround(l.strokeWidth))), cv::LINE_AA, kShift);
    for (const auto& d : f.dots)
        cv::circle(m, fixedPoint(d.x, d.y), static_cast<int>(std::lround(d.radius * (1 << kShift))),
                   bgr(d.colour), cv::FILLED, cv::LINE_AA, kShift);
    for (const auto& t : f.labels)
        cv::putText(m, t.text, cv::Point(static_cast<int>(t.x), static_cast<int>(t.y)),
                    cv::FONT_HERSHEY_SIMPLEX, t.size / 30.0, bgr(t.colour), 1, cv::LINE_AA);
    if (!cv::imwrite(path, m)) throw std::runtime_error(path + ": cannot write the PNG");
}

}  // namespace imphoton::io
