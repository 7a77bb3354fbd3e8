// Line plots drawn with Cairo: axes with round-number ticks, grid, labels,
// a legend, one line per series. NaN values leave gaps.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sixmat::viz {

struct Series {
  std::string name;
  std::vector<double> x, y;  // same length
  int colour = -1;           // index into series_colour; -1: the series' position
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

/// Tick positions: round numbers (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Writes the plot as PNG. Throws std::invalid_argument when no series has a
/// finite point, std::runtime_error naming the file when it cannot be written.
void write_line_plot(const LinePlot& plot, const std::filesystem::path& file, int width = 1000,
                     int height = 600);

}  // namespace sixmat::viz
