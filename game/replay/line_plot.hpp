#pragma once
// LinePlot: a small line chart (title, axes with tick labels, axis labels, named series with a
// legend, horizontal reference lines, shaded x ranges) drawn into an Image, so a benchmark
// report can carry its figures as PNGs without a plotting dependency. Text is stb_easy_font.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"
#include "rubble/render/image.hpp"

namespace rubble::replay {

using PlotColor = std::array<std::uint8_t, 3>;

// One curve: x[i], y[i] joined in order. Points with a non-finite coordinate are skipped.
struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  PlotColor color{31, 119, 180};
};

// A horizontal line across the plot at y (a budget, a target), named in the legend.
struct PlotLine {
  std::string name;
  double y = 0.0;
  PlotColor color{214, 39, 40};
};

// A shaded x range [x0, x1) (warm-up frames), named in the legend.
struct PlotBand {
  std::string name;
  double x0 = 0.0, x1 = 0.0;
  PlotColor color{225, 225, 225};
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotLine> lines;
  std::vector<PlotBand> bands;
  int width = 900, height = 480;
};

// A distinct colour for the i-th series (a ten-colour cycle).
PlotColor plot_palette(std::size_t i);

// Draws the plot. The axes span every point, line and band (y from 0 where all values are
// positive); an empty plot still gets its frame, title and labels.
render::Image draw_line_plot(const LinePlot& plot);

// Draws the plot and writes it as a PNG.
Result<void> write_line_plot(const LinePlot& plot, const std::filesystem::path& path);

}  // namespace rubble::replay
