#include "imphoton/io/svg_plot.h"

#include "imphoton/io/markup.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace imphoton::io {

namespace {

std::string decadeLabel(int e) {
    if (e >= -2 && e <= 3) {
        std::ostringstream s;
        s << std::pow(10.0, e);
        return s.str();
    }
    return "1e" + std::to_string(e);
}

}  // namespace

std::string logLogPlotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                          const std::string& xLabel, const std::string& yLabel) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& s : series)
        for (size_t i = 0; i < s.x.size(); ++i)
            if (s.x[i] > 0 && s.y[i] > 0 && std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
                x0 = std::min(x0, std::log10(s.x[i])), x1 = std::max(x1, std::log10(s.x[i]));
                y0 = std::min(y0, std::log10(s.y[i])), y1 = std::max(y1, std::log10(s.y[i]));
            }
    if (x0 > x1) x0 = -1, x1 = 1, y0 = -2, y1 = 0;
    x0 = std::floor(x0), x1 = std::max(x0 + 1, std::ceil(x1));
    y0 = std::floor(y0), y1 = std::max(y0 + 1, std::ceil(y1));
    const double W = 720, H = 480, L = 80, R = 190, T = 40, B = 60;
    auto px = [&](double lx) { return L + (lx - x0) / (x1 - x0) * (W - L - R); };
    auto py = [&](double ly) { return H - B - (ly - y0) / (y1 - y0) * (H - T - B); };
    static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#17becf"};
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n";
    o << "<text x=\"" << L << "\" y=\"24\" font-size=\"15\">" << escapeMarkup(title) << "</text>\n";
    for (int e = static_cast<int>(x0); e <= static_cast<int>(x1); ++e)
        o << "<line x1=\"" << px(e) << "\" y1=\"" << py(y0) << "\" x2=\"" << px(e) << "\" y2=\""
          << py(y1) << "\" stroke=\"#ddd\"/><text x=\"" << px(e) << "\" y=\"" << H - B + 18
          << "\" text-anchor=\"middle\">" << decadeLabel(e) << "</text>\n";
    for (int e = static_cast<int>(y0); e <= static_cast<int>(y1); ++e)
        o << "<line x1=\"" << px(x0) << "\" y1=\"" << py(e) << "\" x2=\"" << px(x1) << "\" y2=\""
          << py(e) << "\" stroke=\"#ddd\"/><text x=\"" << L - 8 << "\" y=\"" << py(e) + 4
          << "\" text-anchor=\"end\">" << decadeLabel(e) << "</text>\n";
    o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\""
      << H - T - B << "\" fill=\"none\" stroke=\"black\"/>\n";
    o << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">"
      << escapeMarkup(xLabel) << "</text>\n";
    o << "<text transform=\"translate(20," << (T + H - B) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << escapeMarkup(yLabel) << "</text>\n";
    for (size_t k = 0; k < series.size(); ++k) {
        const char* c = colours[k % 7];
        o << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" points=\"";
        for (size_t i = 0; i < series[k].x.size(); ++i) {
            const double x = series[k].x[i], y = series[k].y[i];
            if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y))
                o << px(std::log10(x)) << "," << py(std::log10(y)) << " ";
        }
        o << "\"/>\n";
        const double ly = T + 16 + 20.0 * static_cast<double>(k);
        o << "<line x1=\"" << W - R + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 36
          << "\" y2=\"" << ly << "\" stroke=\"" << c << "\" stroke-width=\"2\"/><text x=\""
          << W - R + 42 << "\" y=\"" << ly + 4 << "\">" << escapeMarkup(series[k].label)
          << "</text>\n";
    }
    o << "</svg>\n";
    return o.str();
}

}  // namespace imphoton::io
