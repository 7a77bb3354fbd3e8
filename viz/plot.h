// Line plots drawn with Cairo: axes with round-number ticks, grid, labels,
// a legend, one line per series. NaN values leave gaps.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sixmat::viz {

enum class Mark { Line, Points, LineAndPoints };

struct Series {
  std::string name;
  std::vector<double> x, y;  // same length
  int colour = -1;           // index into series_colour; -1: the series' position
  Mark mark = Mark::Line;
  std::vector<std::size_t> highlighted;  // indices of points ringed (a Pareto front, say)
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool log_x = false, log_y = false;  // log axes skip values <= 0 like NaN
  std::string highlight_name;         // legend entry for ringed points ("" = none)
};

/// Tick positions: round numbers (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// Log-axis ticks covering [lo, hi] (lo > 0): powers of ten, with 2 and 5 times
/// them when the range spans fewer than three decades.
std::vector<double> log_ticks(double lo, double hi);

/// Writes the plot as PNG. Throws std::invalid_argument when no series has a
/// finite point, std::runtime_error naming the file when it cannot be written.
void write_line_plot(const LinePlot& plot, const std::filesystem::path& file, int width = 1000,
                     int height = 600);

}  // namespace sixmat::viz
