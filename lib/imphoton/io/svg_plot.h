#pragma once
// Line plots as SVG documents (no dependencies): error against run time on log-log axes, and
// a quantity over time on linear axes with marked intervals.
#include <string>
#include <vector>

namespace imphoton::io {

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;  ///< points with x > 0 and y > 0 are drawn
};

/// An interval of x to mark (shaded) behind the lines; the first band's label goes into the
/// legend.
struct PlotBand {
    double x0 = 0, x1 = 0;
    std::string label;
};

/// Renders the series as polylines with decade grid lines, axis labels and a legend.
std::string logLogPlotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                          const std::string& xLabel, const std::string& yLabel);

/// The same on linear axes, y from 0; x ticks every xTick (0: chosen), bands shaded.
std::string linearPlotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                          const std::string& xLabel, const std::string& yLabel,
                          const std::vector<PlotBand>& bands = {}, double xTick = 0);

}  // namespace imphoton::io
