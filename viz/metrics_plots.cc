#include "metrics_plots.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bounded_read.h"
#include "plot.h"

namespace sixmat::viz {

namespace fs = std::filesystem;

namespace {

// A metrics file read back for its plots: far beyond any a run writes.
constexpr std::uint64_t kMaxMetricsBytes = 1ull << 30;

/// Splits one CSV line (quotes as metrics_writer writes them).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"')
        out.back() += '"', ++k;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

int MetricsTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == name) return static_cast<int>(k);
  }
  return -1;
}

MetricsTable read_metrics_csv(const fs::path& file) {
  // Bounded and regular files only (support/bounded_read.h), as every read.
  std::istringstream in(read_bounded_file(file, kMaxMetricsBytes, "the metrics file"));
  MetricsTable t;
  std::string line;
  long long n = 0;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ":1: empty metrics file");
  ++n;
  t.columns = split_csv(line);
  const int ent = t.column("entity");
  for (const char* need : {"time", "entity", "cx", "cy", "cz"}) {
    if (t.column(need) < 0) {
      throw std::runtime_error(file.string() + ":1: the header lacks the column '" + need + "'");
    }
  }
  t.values.resize(t.columns.size());
  const int unit = t.column("progress_unit");  // text, like entity
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != t.columns.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": expected " +
                               std::to_string(t.columns.size()) + " fields, found " +
                               std::to_string(f.size()));
    }
    for (std::size_t c = 0; c < f.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (static_cast<int>(c) == unit) {
        if (t.progress_unit.empty()) t.progress_unit = f[c];
      } else if (static_cast<int>(c) != ent && !f[c].empty()) {
        const auto [p, ec] = std::from_chars(f[c].data(), f[c].data() + f[c].size(), v);
        if (ec != std::errc() || p != f[c].data() + f[c].size()) {
          throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": column '" +
                                   t.columns[c] + "' holds '" + f[c] + "', not a number");
        }
      }
      t.values[c].push_back(v);
    }
    t.entity.push_back(f[ent]);
  }
  if (t.rows() == 0) throw std::runtime_error(file.string() + ": the metrics file has no rows");
  return t;
}

std::vector<fs::path> write_metrics_plots(const fs::path& csv, const fs::path& prefix, int width,
                                          int height) {
  const MetricsTable t = read_metrics_csv(csv);
  const auto& time = t.values[t.column("time")];
  const auto& cx = t.values[t.column("cx")];
  const auto& cy = t.values[t.column("cy")];
  const auto& cz = t.values[t.column("cz")];
  const int pcol = t.column("progress");
  bool has_progress = false;
  if (pcol >= 0) {
    for (double v : t.values[pcol]) has_progress = has_progress || std::isfinite(v);
  }
  // Rows by entity, in order of first appearance.
  std::vector<std::string> names;
  std::vector<std::vector<std::size_t>> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    std::size_t e = 0;
    while (e < names.size() && names[e] != t.entity[r]) ++e;
    if (e == names.size()) names.push_back(t.entity[r]), rows.emplace_back();
    rows[e].push_back(r);
  }
  LinePlot progress{has_progress ? "Progress along the terrain" : "Distance from the start",
                    "time (time units)",
                    has_progress ? "progress along the terrain (" +
                                       (t.progress_unit.empty() ? std::string("terrain's unit")
                                                                : t.progress_unit) + ")"
                                 : "distance of the centroid from its start (length units)",
                    {},
                    false,
                    false,
                    "",
                    {}};
  LinePlot speed{"Centroid speed", "time (time units)", "speed (length units per time unit)", {}, false, false, "", {}};
  // Off the terrain, progress means nothing: the line stops where the entity
  // left, marked with a ring (on_terrain = 0 rows are gaps).
  const int on_col = t.column("on_terrain");
  Series left{"last row on the terrain", {}, {}, static_cast<int>(names.size()), Mark::Points, {}, {}};
  for (std::size_t e = 0; e < names.size(); ++e) {
    Series p{names[e], {}, {}, static_cast<int>(e), Mark::Line, {}, {}},
        s{names[e], {}, {}, static_cast<int>(e), Mark::Line, {}, {}};
    const std::size_t r0 = rows[e].front();
    bool was_on = false;
    for (std::size_t k = 0; k < rows[e].size(); ++k) {
      const std::size_t r = rows[e][k];
      const bool off = on_col >= 0 && t.values[on_col][r] == 0.0;
      p.x.push_back(time[r]);
      p.y.push_back(off ? std::numeric_limits<double>::quiet_NaN()
                    : has_progress ? t.values[pcol][r]
                                   : std::hypot(cx[r] - cx[r0], cy[r] - cy[r0], cz[r] - cz[r0]));
      if (off && was_on && k > 0) {
        left.x.push_back(p.x[k - 1]);
        left.y.push_back(p.y[k - 1]);
        const int lcol = t.column("left_terrain_step");
        const double at = lcol >= 0 ? t.values[lcol][r] : std::numeric_limits<double>::quiet_NaN();
        left.labels.push_back(std::isfinite(at) ? names[e] + " left at step " + std::to_string(static_cast<long long>(at))
                                                : names[e] + " left");
      }
      was_on = !off;
      if (k > 0) {
        const std::size_t q = rows[e][k - 1];
        const double dt = time[r] - time[q];
        if (dt > 0) {
          s.x.push_back(0.5 * (time[r] + time[q]));
          s.y.push_back(std::hypot(cx[r] - cx[q], cy[r] - cy[q], cz[r] - cz[q]) / dt);
        }
      }
    }
    progress.series.push_back(std::move(p));
    speed.series.push_back(std::move(s));
  }
  if (!left.x.empty()) progress.series.push_back(std::move(left));
  // The whole run on the time axis, also where progress is a gap.
  for (double x : time) {
    if (std::isfinite(x)) progress.x_min = std::min(progress.x_min, x), progress.x_max = std::max(progress.x_max, x);
  }
  const fs::path fp = prefix.string() + "_progress.png", fsp = prefix.string() + "_speed.png";
  write_line_plot(progress, fp, width, height);
  std::vector<fs::path> out = {fp};
  bool any_speed = false;
  for (const Series& s : speed.series) any_speed = any_speed || !s.x.empty();
  if (any_speed) {
    write_line_plot(speed, fsp, width, height);
    out.push_back(fsp);
  }
  return out;
}

}  // namespace sixmat::viz
