#pragma once
// A line drawing — segments, dots and text in pixel coordinates, y down — written as SVG or,
// by the file's extension, as PNG (rasterised with OpenCV, antialiased). For figures that are
// not plots against axes (svg_plot.h draws those): the HUD's distortion grids.
#include <string>
#include <vector>

namespace imphoton::io {

struct FigureColour {
    unsigned char r = 0, g = 0, b = 0;
};

struct Figure {
    int width = 640, height = 480;
    struct Segment {
        double x0, y0, x1, y1, strokeWidth;
        FigureColour colour;
    };
    struct Dot {
        double x, y, radius;
        FigureColour colour;
    };
    struct Label {
        double x, y, size;  ///< baseline start, font size in px
        std::string text;
        FigureColour colour;
    };
    std::vector<Segment> segments;
    std::vector<Dot> dots;
    std::vector<Label> labels;
};

std::string figureSvg(const Figure& f);

/// Writes `path`: PNG when it ends in ".png" (any case), SVG otherwise.
void writeFigure(const std::string& path, const Figure& f);

}  // namespace imphoton::io
