#pragma once
// Error against run time on log-log axes, as an SVG document (no dependencies).
#include <string>
#include <vector>

namespace imphoton::io {

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;  ///< points with x > 0 and y > 0 are drawn
};

/// Renders the series as polylines with decade grid lines, axis labels and a legend.
std::string logLogPlotSvg(const std::vector<PlotSeries>& series, const std::string& title,
                          const std::string& xLabel, const std::string& yLabel);

}  // namespace imphoton::io
