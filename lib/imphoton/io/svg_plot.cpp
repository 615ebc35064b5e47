#include "imphoton/io/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "imphoton/io/markup.h"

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

// One axis of a plot: its range in plotted units (log10 of the value on a log axis) and the
// ticks with their labels.
struct Axis {
    bool log = false;
    double lo = 0, hi = 1;
    std::vector<std::pair<double, std::string>> ticks;
    double map(double v) const { return log ? std::log10(v) : v; }
    bool drawable(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

Axis logAxis(double lo, double hi) {
    Axis a;
    a.log = true;
    if (lo > hi) lo = -1, hi = 1;
    a.lo = std::floor(lo), a.hi = std::max(a.lo + 1, std::ceil(hi));
    for (int e = static_cast<int>(a.lo); e <= static_cast<int>(a.hi); ++e)
        a.ticks.push_back({e, decadeLabel(e)});
    return a;
}

// A linear axis from lo to hi with about five ticks at 1, 2 or 5 times a power of ten.
Axis linearAxis(double lo, double hi, double tick) {
    Axis a;
    if (!(hi > lo)) hi = lo + 1;
    if (!(tick > 0)) {
        const double raw = (hi - lo) / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
        tick = raw / p < 1.5 ? p : raw / p < 3.5 ? 2 * p : raw / p < 7.5 ? 5 * p : 10 * p;
    }
    a.lo = std::floor(lo / tick) * tick, a.hi = std::ceil(hi / tick) * tick;
    for (double v = a.lo; v <= a.hi + 1e-9 * tick; v += tick) {
        std::ostringstream s;
        s << (std::fabs(v) < 1e-12 * tick ? 0.0 : v);
        a.ticks.push_back({v, s.str()});
    }
    return a;
}

std::string plotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                    const std::string& xLabel, const std::string& yLabel, const Axis& ax,
                    const Axis& ay, const std::vector<PlotBand>& bands) {
    const double W = 720, H = 480, L = 80, R = 190, T = 40, B = 60;
    auto px = [&](double x) { return L + (x - ax.lo) / (ax.hi - ax.lo) * (W - L - R); };
    auto py = [&](double y) { return H - B - (y - ay.lo) / (ay.hi - ay.lo) * (H - T - B); };
    static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#17becf"};
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n";
    o << "<text x=\"" << L << "\" y=\"24\" font-size=\"15\">" << escapeMarkup(title) << "</text>\n";
    for (const PlotBand& b : bands) {
        const double b0 = std::clamp(px(ax.map(b.x0)), L, W - R);
        const double b1 = std::clamp(px(ax.map(b.x1)), L, W - R);
        o << "<rect x=\"" << b0 << "\" y=\"" << T << "\" width=\"" << std::max(1.0, b1 - b0)
          << "\" height=\"" << H - T - B << "\" fill=\"#ffe08a\" fill-opacity=\"0.6\"/>\n";
    }
    for (const auto& [v, label] : ax.ticks)
        o << "<line x1=\"" << px(v) << "\" y1=\"" << py(ay.lo) << "\" x2=\"" << px(v) << "\" y2=\""
          << py(ay.hi) << "\" stroke=\"#ddd\"/><text x=\"" << px(v) << "\" y=\"" << H - B + 18
          << "\" text-anchor=\"middle\">" << label << "</text>\n";
    for (const auto& [v, label] : ay.ticks)
        o << "<line x1=\"" << px(ax.lo) << "\" y1=\"" << py(v) << "\" x2=\"" << px(ax.hi)
          << "\" y2=\"" << py(v) << "\" stroke=\"#ddd\"/><text x=\"" << L - 8 << "\" y=\""
          << py(v) + 4 << "\" text-anchor=\"end\">" << label << "</text>\n";
    o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\""
      << H - T - B << "\" fill=\"none\" stroke=\"black\"/>\n";
    o << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">"
      << escapeMarkup(xLabel) << "</text>\n";
    o << "<text transform=\"translate(20," << (T + H - B) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << escapeMarkup(yLabel) << "</text>\n";
    double ly = T + 16;
    for (size_t k = 0; k < series.size(); ++k, ly += 20) {
        const char* c = colours[k % 7];
        o << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"2\" points=\"";
        for (size_t i = 0; i < series[k].x.size(); ++i) {
            const double x = series[k].x[i], y = series[k].y[i];
            if (ax.drawable(x) && ay.drawable(y)) o << px(ax.map(x)) << "," << py(ay.map(y)) << " ";
        }
        o << "\"/>\n";
        o << "<line x1=\"" << W - R + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 36
          << "\" y2=\"" << ly << "\" stroke=\"" << c << "\" stroke-width=\"2\"/><text x=\""
          << W - R + 42 << "\" y=\"" << ly + 4 << "\">" << escapeMarkup(series[k].label)
          << "</text>\n";
    }
    if (!bands.empty() && !bands.front().label.empty())
        o << "<rect x=\"" << W - R + 12 << "\" y=\"" << ly - 6 << "\" width=\"24\" height=\"12\" "
          << "fill=\"#ffe08a\"/><text x=\"" << W - R + 42 << "\" y=\"" << ly + 4 << "\">"
          << escapeMarkup(bands.front().label) << "</text>\n";
    o << "</svg>\n";
    return o.str();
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
    return plotSvg(series, title, xLabel, yLabel, logAxis(x0, x1), logAxis(y0, y1), {});
}

std::string linearPlotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                          const std::string& xLabel, const std::string& yLabel,
                          const std::vector<PlotBand>& bands, double xTick) {
    double x0 = 1e300, x1 = -1e300, y1 = 0;
    for (const auto& s : series)
        for (size_t i = 0; i < s.x.size(); ++i)
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
                x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
                y1 = std::max(y1, s.y[i]);
            }
    if (x0 > x1) x0 = 0, x1 = 1;
    return plotSvg(series, title, xLabel, yLabel, linearAxis(x0, x1, xTick),
                   linearAxis(0, y1 > 0 ? y1 : 1, 0), bands);
}

}  // namespace imphoton::io
