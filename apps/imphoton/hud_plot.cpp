#include "hud_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "imphoton/core/format.h"
#include "imphoton/io/figure.h"

namespace imphoton::cli {

namespace {

constexpr io::FigureColour kIdeal{170, 170, 170}, kTraced{30, 80, 200}, kGhost{210, 40, 40},
    kText{20, 20, 20};

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

// A round magnification (1, 2, 5 x 10^k, at least 1) that draws an offset of `px` at about
// `target` px.
double roundFactor(double px, double target) {
    if (!(px > 0) || target <= px) return 1;
    const double raw = target / px;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * decade <= raw) return m * decade;
    return decade;
}

}  // namespace

void writeEyeboxPlot(const std::string& path, const hud::EyeboxOptics& r) {
    const hud::EyeboxSettings& s = r.settings;
    constexpr double panelW = 320, panelH = 200, margin = 30, header = 46;
    io::Figure fig;
    fig.width = static_cast<int>(s.eyeboxColumns * panelW);
    fig.height = static_cast<int>(header + s.eyeboxRows * panelH);

    // One scale for every panel: the ideal grids' extent fills a panel.
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (const hud::EyePointOptics& e : r.eyes)
        for (const hud::ImagePointOptics& q : e.points)
            if (q.traced) {
                // The ideal and the traced grid (unmagnified) both fit.
                const hud::ImagePointOptics& mid = e.points[e.points.size() / 2];
                for (double cx : {q.idealTanX - mid.idealTanX, q.tanX - mid.idealTanX})
                    xmin = std::min(xmin, cx), xmax = std::max(xmax, cx);
                for (double cy : {q.idealTanY - mid.idealTanY, q.tanY - mid.idealTanY})
                    ymin = std::min(ymin, cy), ymax = std::max(ymax, cy);
            }
    if (!(xmax > xmin && ymax > ymin)) xmin = -1, xmax = 1, ymin = -1, ymax = 1;
    const double scale =
        std::min((panelW - 2 * margin) / (xmax - xmin), (panelH - 2 * margin - 14) / (ymax - ymin));
    // Magnifications, never below 1: the 90th percentile of the distortions drawn at a third of
    // a grid cell, of the ghost offsets at half a cell (a few extreme points at the eyebox's
    // edge would otherwise shrink the rest out of sight).
    const double cell = scale * (xmax - xmin) / std::max(1, s.imageColumns - 1);
    std::vector<double> ds, gs;
    for (const hud::EyePointOptics& e : r.eyes)
        for (const hud::ImagePointOptics& q : e.points) {
            if (!q.traced) continue;
            ds.push_back(std::hypot(q.tanX - q.idealTanX, q.tanY - q.idealTanY) * scale);
            if (q.ghostSeparationArcmin)
                gs.push_back(std::hypot(q.ghostTanX - q.tanX, q.ghostTanY - q.tanY) * scale);
        }
    const double kd = roundFactor(percentile(ds, 0.9), cell / 3);
    const double kg = roundFactor(percentile(gs, 0.9), cell / 2);
    const double gmax = gs.empty() ? 0 : *std::max_element(gs.begin(), gs.end());
    fig.labels.push_back(
        {10, 20, 15, "Virtual image over the eyebox (eye points as seen from behind the driver)",
         kText});
    std::string legend = "grey: ideal grid   blue: traced image, deviations x" + formatFixed(kd, 0);
    if (gmax > 0) legend += "   red: ghost offset x" + formatFixed(kg, 0);
    fig.labels.push_back({10, 38, 12, legend, kText});

    for (const hud::EyePointOptics& e : r.eyes) {
        const double ox = e.column * panelW, oy = header + e.row * panelH;
        const hud::ImagePointOptics& mid = e.points[e.points.size() / 2];
        auto px = [&](double tx) { return ox + margin + (tx - mid.idealTanX - xmin) * scale; };
        auto py = [&](double ty) {
            return oy + margin + 14 + (ymax - (ty - mid.idealTanY)) * scale;
        };
        auto at = [&](int c, int rr) -> const hud::ImagePointOptics& {
            return e.points[static_cast<size_t>(rr * s.imageColumns + c)];
        };
        auto traced = [&](const hud::ImagePointOptics& q, double* x, double* y) {
            *x = px(q.idealTanX + kd * (q.tanX - q.idealTanX));
            *y = py(q.idealTanY + kd * (q.tanY - q.idealTanY));
        };
        for (int rr = 0; rr < s.imageRows; ++rr)
            for (int c = 0; c < s.imageColumns; ++c) {
                const hud::ImagePointOptics& q = at(c, rr);
                if (!q.traced) continue;
                for (auto [nc, nr] : {std::pair{c + 1, rr}, std::pair{c, rr + 1}}) {
                    if (nc >= s.imageColumns || nr >= s.imageRows || !at(nc, nr).traced) continue;
                    const hud::ImagePointOptics& n = at(nc, nr);
                    fig.segments.push_back({px(q.idealTanX), py(q.idealTanY), px(n.idealTanX),
                                            py(n.idealTanY), 1, kIdeal});
                    double x0, y0, x1, y1;
                    traced(q, &x0, &y0);
                    traced(n, &x1, &y1);
                    fig.segments.push_back({x0, y0, x1, y1, 1.5, kTraced});
                }
                double x, y;
                traced(q, &x, &y);
                fig.dots.push_back({x, y, 2, kTraced});
                if (q.ghostSeparationArcmin)
                    fig.segments.push_back({x, y, x + kg * (q.ghostTanX - q.tanX) * scale,
                                            y - kg * (q.ghostTanY - q.tanY) * scale, 1.5, kGhost});
            }
        std::string title = e.name + ": max " + formatFixed(e.distortionMaxMrad, 1) + " mrad";
        if (e.ghostSeparationMaxArcmin)
            title += ", ghost " + formatFixed(*e.ghostSeparationMaxArcmin, 1) + " arcmin";
        fig.labels.push_back({ox + 10, oy + 18, 12, title, kText});
    }
    io::writeFigure(path, fig);
}

}  // namespace imphoton::cli
