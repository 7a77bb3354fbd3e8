// Line plots drawn with Cairo: axes with round-number ticks, grid, labels,
// a legend, one line per series. NaN values leave gaps.
#pragma once

#include <filesystem>
#include <limits>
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
  std::vector<std::string> labels;       // per point, written beside it ("" or absent: none)
};

/// A vertical line across the plot at x (a predicted limit, say), dashed,
/// in the colour of series_colour(colour), its label near the top.
struct VerticalLine {
  double x = 0;
  std::string label;
  int colour = 0;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool log_x = false, log_y = false;  // log axes skip values <= 0 like NaN
  std::string highlight_name;         // legend entry for ringed points ("" = none)
  std::vector<VerticalLine> vertical_lines;
  /// The x axis covers at least [x_min, x_max] (inf, -inf: only the data).
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
};

/// Tick labels of a log axis, all in one style: plain numbers ("0.01",
/// "1000") when every tick lies in [1e-3, 1e4), powers of ten ("10⁻⁴",
/// "2×10³") when any does not.
std::vector<std::string> log_tick_labels(const std::vector<double>& ticks, bool powers);
/// True when some tick lies outside [1e-3, 1e4): the axis needs powers of ten.
bool needs_powers(const std::vector<double>& ticks);

/// Tick positions: round numbers (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// Log-axis ticks covering [lo, hi] (lo > 0): powers of ten, with 2 and 5 times
/// them when the range spans fewer than three decades.
std::vector<double> log_ticks(double lo, double hi);

/// Writes the plot as PNG. Throws std::invalid_argument when no series has a
/// finite point, std::runtime_error naming the file when it cannot be written.
void write_line_plot(const LinePlot& plot, const std::filesystem::path& file, int width = 1000,
                     int height = 600);
/// The same plot as PNG bytes, for a writer that places them itself (under an
/// output folder).
std::string line_plot_png(const LinePlot& plot, int width = 1000, int height = 600);

}  // namespace sixmat::viz
