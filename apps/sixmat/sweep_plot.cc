#include "sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "plot.h"

namespace sixmat::cli {

void write_sweep_plot(const sweep::PlotSpec& p, const sweep::Table& table, const std::vector<sweep::RunResult>& rows,
                      const OutputFolder& folder) {
  const std::filesystem::path file = folder.join(p.file);
  // Series in order of first appearance, each sorted by x.
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  for (const sweep::RunResult& r : rows) {
    // A diverged run's values are of a state it never finished: not a result.
    if (r.end == sweep::End::Diverged || r.end == sweep::End::Failed) continue;
    const double x = table.number(r, p.x), y = table.number(r, p.y);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    const std::string s = p.series.empty() ? p.y : p.series + " = " + table.text(r, p.series);
    if (!points.count(s)) order.push_back(s);
    points[s].emplace_back(x, y);
  }
  if (order.empty()) throw std::runtime_error(file.string() + ": no run has both '" + p.x + "' and '" + p.y + "'");
  viz::LinePlot plot;
  plot.title = p.title.empty() ? p.y + " against " + p.x : p.title;
  plot.x_label = p.x_label.empty() ? p.x : p.x_label;
  plot.y_label = p.y_label.empty() ? p.y : p.y_label;
  for (const std::string& s : order) {
    auto& xy = points[s];
    std::stable_sort(xy.begin(), xy.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    viz::Series series;
    series.name = s;
    series.mark = viz::Mark::LineAndPoints;
    for (const auto& [x, y] : xy) {
      series.x.push_back(x);
      series.y.push_back(y);
    }
    plot.series.push_back(std::move(series));
  }
  try {
    folder.write_file(p.file, viz::line_plot_png(plot));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace sixmat::cli
