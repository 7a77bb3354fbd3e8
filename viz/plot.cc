#include "plot.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "annotations.h"
#include "canvas.h"
#include "file_write.h"
#include "palette.h"
#include "point_labels.h"

namespace sixmat::viz {

namespace {

constexpr Rgb kInk{0.13, 0.14, 0.17};
constexpr Rgb kGrid{0.88, 0.89, 0.92};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  /// Grows a degenerate range and pads a proper one by `pad` of its width.
  void widen(double pad) {
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
      const double d = std::max(1.0, std::abs(hi) * 0.1);
      lo -= d, hi += d;
    } else {
      const double d = (hi - lo) * pad;
      lo -= d, hi += d;
    }
  }
};

// One axis: linear, or log10 (values <= 0 have no place and count as gaps).
struct Axis {
  bool log = false;
  Range range;  // in axis units (log10 of the value on a log axis)
  double unit(double v) const {
    if (!log) return v;
    return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
  }
};

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buf[48];
  const double r = std::round(v / step) * step;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(r) < 0.5 * step ? 0.0 : r);
  return buf;
}

std::string superscript(int n) {
  static const char* digits[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                 "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string out = n < 0 ? "\u207b" : "";
  const std::string d = std::to_string(n < 0 ? -n : n);
  for (char c : d) out += digits[c - '0'];
  return out;
}

}  // namespace

bool needs_powers(const std::vector<double>& ticks) {
  for (double v : ticks) {
    if (v < 1e-3 * (1 - 1e-9) || v >= 1e4 * (1 - 1e-9)) return true;
  }
  return false;
}

std::vector<std::string> log_tick_labels(const std::vector<double>& ticks, bool powers) {
  std::vector<std::string> out;
  for (double v : ticks) {
    char buf[48];
    if (!powers) {
      std::snprintf(buf, sizeof buf, "%g", v);
      out.push_back(buf);
      continue;
    }
    const int exponent = static_cast<int>(std::floor(std::log10(v) + 1e-9));
    const double mantissa = std::round(v / std::pow(10.0, exponent));
    std::string label = mantissa == 1.0 ? "" : (std::to_string(static_cast<int>(mantissa)) + "\u00d7");
    out.push_back(label + "10" + superscript(exponent));
  }
  return out;
}

namespace {

// Tick positions (axis units) and their labels.
struct Ticks {
  std::vector<double> at;
  std::vector<std::string> label;
};

Ticks axis_ticks(const Axis& a, int target, bool powers) {
  Ticks t;
  if (a.log) {
    const std::vector<double> v = log_ticks(std::pow(10.0, a.range.lo), std::pow(10.0, a.range.hi));
    for (double x : v) t.at.push_back(std::log10(x));
    t.label = log_tick_labels(v, powers);
    return t;
  }
  t.at = nice_ticks(a.range.lo, a.range.hi, target);
  const double step = t.at.size() > 1 ? t.at[1] - t.at[0] : 1.0;
  for (double v : t.at) t.label.push_back(tick_label(v, step));
  return t;
}

bool draws_line(Mark m) { return m != Mark::Points; }
bool draws_points(Mark m) { return m != Mark::Line; }

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo)) return out;
  const double step = nice_step((hi - lo) / std::max(1, target));
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
    out.push_back(k * step);
  return out;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> out;
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return out;
  const int first = static_cast<int>(std::floor(std::log10(lo))),
            last = static_cast<int>(std::ceil(std::log10(hi)));
  const bool fine = std::log10(hi) - std::log10(lo) < 2.5;
  const int step = std::max(1, (last - first + 7) / 8);  // at most ~8 decade labels
  for (int e = first; e <= last; ++e) {
    const double decade = std::pow(10.0, e);
    for (double f : {1.0, 2.0, 5.0}) {
      if (f != 1.0 && !fine) continue;
      if (f == 1.0 && (e - first) % step != 0) continue;
      const double v = f * decade;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
    }
  }
  return out;
}

void write_line_plot(const LinePlot& plot, const std::filesystem::path& file, int width,
                     int height) {
  write_file_durably(file, line_plot_png(plot, width, height));
}

std::string line_plot_png(const LinePlot& plot, int width, int height) {
  Axis xa{plot.log_x, {}}, ya{plot.log_y, {}};
  for (const Series& s : plot.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      const double x = xa.unit(s.x[k]), y = ya.unit(s.y[k]);
      if (std::isfinite(x) && std::isfinite(y)) xa.range.add(x), ya.range.add(y);
    }
  }
  if (!xa.range.empty()) xa.range.add(xa.unit(plot.x_min)), xa.range.add(xa.unit(plot.x_max));
  if (xa.range.empty())
    throw std::invalid_argument("nothing to plot for '" + plot.title + "': no finite points" +
                                (plot.log_x || plot.log_y ? " (log axes need values > 0)" : ""));
  if (xa.range.hi - xa.range.lo <= 0 || xa.log) xa.range.widen(xa.log ? 0.04 : 0);
  ya.range.widen(0.06);

  Canvas canvas(width, height);
  cairo_t* cr = canvas.cr();
  const double fs = font_size(width, height);
  const double left = 5.8 * fs, top = 3.4 * fs, bottom = height - 3.8 * fs;
  double right = width - 1.6 * fs;
  const Range& xr = xa.range;
  const Range& yr = ya.range;
  auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * (right - left); };
  auto py = [&](double y) { return bottom - (y - yr.lo) / (yr.hi - yr.lo) * (bottom - top); };
  const double dot = std::max(2.5, 0.28 * fs), ring = std::max(5.0, 0.6 * fs);

  // The legend's box, and where it goes: inside the axes in the corner that
  // covers no point, line or point label (ties: top left first), or, when
  // every corner would cover some, in a column right of the axes.
  bool any_ring = false;
  for (const Series& s : plot.series) any_ring = any_ring || !s.highlighted.empty();
  const bool ring_row = any_ring && !plot.highlight_name.empty();
  double bw = 0, bh = 0;
  if (!plot.series.empty()) {
    double w = ring_row ? canvas.text_width(plot.highlight_name, 0.9 * fs) : 0;
    for (const Series& s : plot.series) w = std::max(w, canvas.text_width(s.name, 0.9 * fs));
    const std::size_t rows = plot.series.size() + (ring_row ? 1 : 0);
    bw = 0.6 * fs + 1.8 * fs + 0.5 * fs + w + 0.6 * fs;
    bh = 2 * 0.6 * fs + 1.4 * fs * (rows - 1) + fs;
  }
  auto corner_box = [&](int corner) {
    return Eigen::Vector2d(corner % 2 == 0 ? left + 0.8 * fs : right - 0.8 * fs - bw,
                           corner < 2 ? top + 0.8 * fs : bottom - 0.8 * fs - bh);
  };
  auto covered_by = [&](const Eigen::Vector2d& c) {
    std::size_t n = 0;
    auto hit = [&](double x, double y, double pad) {
      return x >= c.x() - pad && x <= c.x() + bw + pad && y >= c.y() - pad && y <= c.y() + bh + pad;
    };
    for (const Series& ser : plot.series) {
      const std::size_t m = std::min(ser.x.size(), ser.y.size());
      for (std::size_t k = 0; k < m; ++k) {
        const double x = xa.unit(ser.x[k]), y = ya.unit(ser.y[k]);
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        n += hit(px(x), py(y), dot);
        if (k < ser.labels.size() && !ser.labels[k].empty()) n += hit(px(x) + 1.5 * fs, py(y) - 0.8 * fs, 0);
        if (!draws_line(ser.mark) || k + 1 >= m) continue;
        const double x2 = xa.unit(ser.x[k + 1]), y2 = ya.unit(ser.y[k + 1]);
        if (!std::isfinite(x2) || !std::isfinite(y2)) continue;
        for (int j = 1; j < 16; ++j) {
          const double f = j / 16.0;
          n += hit(px(x + f * (x2 - x)), py(y + f * (y2 - y)), 1.0);
        }
      }
    }
    return n;
  };
  Eigen::Vector2d legend_at(0, 0);
  if (bw > 0) {
    std::size_t fewest = static_cast<std::size_t>(-1);
    for (int corner = 0; corner < 4; ++corner) {
      const std::size_t n = covered_by(corner_box(corner));
      if (n < fewest) fewest = n, legend_at = corner_box(corner);
    }
    if (fewest > 0 && width - bw - 3.0 * fs > 0.55 * width) {
      right = width - bw - 2.4 * fs;
      legend_at = Eigen::Vector2d(right + 0.8 * fs, top);
    }
  }

  canvas.text(plot.title, left, 1.1 * fs, 1.3 * fs, kInk, Align::Start, Align::Start, true);
  // Grid and ticks.
  // One tick style for the whole chart: powers of ten on every log axis as
  // soon as one of them needs them.
  bool powers = false;
  for (const Axis* a : {&xa, &ya}) {
    if (a->log) powers = powers || needs_powers(log_ticks(std::pow(10.0, a->range.lo), std::pow(10.0, a->range.hi)));
  }
  const Ticks xt = axis_ticks(xa, std::max(3, width / 140), powers);
  const Ticks yt = axis_ticks(ya, std::max(3, height / 90), powers);
  cairo_set_line_width(cr, 1.0);
  for (std::size_t k = 0; k < xt.at.size(); ++k) {
    const double x = std::round(px(xt.at[k])) + 0.5;
    canvas.set_colour(kGrid);
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
    cairo_stroke(cr);
    canvas.set_colour(kInk);
    cairo_move_to(cr, x, bottom);
    cairo_line_to(cr, x, bottom + 0.4 * fs);
    cairo_stroke(cr);
    canvas.text(xt.label[k], x, bottom + 0.6 * fs, 0.9 * fs, kInk, Align::Centre, Align::Start);
  }
  for (std::size_t k = 0; k < yt.at.size(); ++k) {
    const double y = std::round(py(yt.at[k])) + 0.5;
    canvas.set_colour(kGrid);
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, right, y);
    cairo_stroke(cr);
    canvas.set_colour(kInk);
    cairo_move_to(cr, left - 0.4 * fs, y);
    cairo_line_to(cr, left, y);
    cairo_stroke(cr);
    canvas.text(yt.label[k], left - 0.6 * fs, y, 0.9 * fs, kInk, Align::End, Align::Centre);
  }
  canvas.set_colour(kInk);
  cairo_rectangle(cr, left + 0.5, top + 0.5, right - left, bottom - top);
  cairo_stroke(cr);
  canvas.text(plot.x_label, 0.5 * (left + right), height - 1.0 * fs, fs, kInk, Align::Centre,
              Align::End);
  cairo_save(cr);
  cairo_translate(cr, 1.4 * fs, 0.5 * (top + bottom));
  cairo_rotate(cr, -0.5 * 3.14159265358979323846);
  canvas.text(plot.y_label, 0, 0, fs, kInk, Align::Centre, Align::Centre);
  cairo_restore(cr);

  // Lines, points and rings, clipped to the plot area.
  auto colour_of = [&](std::size_t s) {
    const Series& ser = plot.series[s];
    return series_colour(ser.colour >= 0 ? ser.colour : static_cast<int>(s));
  };
  // The points' labels, placed all at once so that none covers another.
  const double label_size = 0.72 * fs;
  std::vector<PointLabel> wanted;
  for (const Series& ser : plot.series) {
    const std::size_t n = std::min({ser.x.size(), ser.y.size(), ser.labels.size()});
    for (std::size_t k = 0; k < n; ++k) {
      const double x = xa.unit(ser.x[k]), y = ya.unit(ser.y[k]);
      if (ser.labels[k].empty() || !std::isfinite(x) || !std::isfinite(y)) continue;
      wanted.push_back({px(x), py(y), canvas.text_width(ser.labels[k], label_size), label_size});
    }
  }
  const std::vector<LabelBox> label_boxes = place_point_labels(wanted, 0.45 * fs, dot);
  std::size_t next_label = 0;
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const Series& ser = plot.series[s];
    const std::size_t n = std::min(ser.x.size(), ser.y.size());
    auto point = [&](std::size_t k, double& x, double& y) {
      x = xa.unit(ser.x[k]), y = ya.unit(ser.y[k]);
      return std::isfinite(x) && std::isfinite(y);
    };
    canvas.set_colour(colour_of(s));
    if (draws_line(ser.mark)) {
      cairo_set_line_width(cr, std::max(1.5, 0.16 * fs));
      cairo_new_path(cr);
      bool pen = false;
      for (std::size_t k = 0; k < n; ++k) {
        double x, y;
        if (!point(k, x, y)) {
          pen = false;
          continue;
        }
        if (pen)
          cairo_line_to(cr, px(x), py(y));
        else
          cairo_move_to(cr, px(x), py(y));
        pen = true;
      }
      cairo_stroke(cr);
    }
    if (draws_points(ser.mark)) {
      for (std::size_t k = 0; k < n; ++k) {
        double x, y;
        if (!point(k, x, y)) continue;
        cairo_new_path(cr);
        cairo_arc(cr, px(x), py(y), dot, 0, 2 * 3.14159265358979323846);
        cairo_fill(cr);
      }
    }
    if (!ser.labels.empty()) {
      for (std::size_t k = 0; k < n && k < ser.labels.size(); ++k) {
        double x, y;
        if (ser.labels[k].empty() || !point(k, x, y)) continue;
        const LabelBox& b = label_boxes[next_label++];
        canvas.text(ser.labels[k], b.x, b.y + b.h, label_size, mix(colour_of(s), kInk, 0.35), Align::Start,
                    Align::End);
      }
      canvas.set_colour(colour_of(s));
    }
    canvas.set_colour(kInk);
    cairo_set_line_width(cr, std::max(1.2, 0.12 * fs));
    for (std::size_t k : ser.highlighted) {
      double x, y;
      if (k >= n || !point(k, x, y)) continue;
      cairo_new_path(cr);
      cairo_arc(cr, px(x), py(y), ring, 0, 2 * 3.14159265358979323846);
      cairo_stroke(cr);
    }
  }
  // Vertical lines (predicted limits): dashed, labelled at the top, the
  // labels of lines close together stacked.
  std::vector<double> label_x;
  for (const VerticalLine& v : plot.vertical_lines) {
    const double x = xa.unit(v.x);
    if (!std::isfinite(x) || x < xr.lo || x > xr.hi) continue;
    const double X = px(x);
    const Rgb c = series_colour(v.colour);
    canvas.set_colour(c, 0.9);
    const double dash[] = {0.6 * fs, 0.4 * fs};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, std::max(1.5, 0.14 * fs));
    cairo_new_path(cr);
    cairo_move_to(cr, X, top);
    cairo_line_to(cr, X, bottom);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    int row = 0;
    for (double other : label_x) row += std::abs(other - X) < 14.0 * fs;
    label_x.push_back(X);
    const double w = canvas.text_width(v.label, 0.75 * fs);
    const bool left_side = X + 0.4 * fs + w > right;
    canvas.text(v.label, left_side ? X - 0.4 * fs : X + 0.4 * fs, top + (1.4 + 1.2 * row) * fs, 0.75 * fs,
                mix(c, kInk, 0.3), left_side ? Align::End : Align::Start, Align::End);
  }
  cairo_restore(cr);

  // The legend, where it was chosen above; the ring entry last when any point is ringed.
  if (bw > 0) {
    const double row = 1.4 * fs, pad = 0.6 * fs, swatch = 1.8 * fs;
    const double x0 = legend_at.x(), y0 = legend_at.y();
    canvas.rounded_rect(x0, y0, bw, bh, 0.4 * fs);
    canvas.set_colour({1, 1, 1}, 0.88);
    cairo_fill_preserve(cr);
    canvas.set_colour({0.7, 0.72, 0.76});
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    const double text_x = x0 + pad + swatch + 0.5 * fs;
    for (std::size_t s = 0; s < plot.series.size(); ++s) {
      const double cy = y0 + pad + 0.5 * fs + row * s;
      const Series& ser = plot.series[s];
      canvas.set_colour(colour_of(s));
      if (draws_line(ser.mark)) {
        cairo_move_to(cr, x0 + pad, cy);
        cairo_line_to(cr, x0 + pad + swatch, cy);
        cairo_set_line_width(cr, std::max(2.0, 0.2 * fs));
        cairo_stroke(cr);
      }
      if (draws_points(ser.mark)) {
        cairo_new_path(cr);
        cairo_arc(cr, x0 + pad + 0.5 * swatch, cy, dot, 0, 2 * 3.14159265358979323846);
        cairo_fill(cr);
      }
      canvas.text(ser.name, text_x, cy, 0.9 * fs, kInk, Align::Start, Align::Centre);
    }
    if (ring_row) {
      const double cy = y0 + pad + 0.5 * fs + row * plot.series.size();
      canvas.set_colour(kInk);
      cairo_set_line_width(cr, std::max(1.2, 0.12 * fs));
      cairo_new_path(cr);
      cairo_arc(cr, x0 + pad + 0.5 * swatch, cy, ring, 0, 2 * 3.14159265358979323846);
      cairo_stroke(cr);
      canvas.text(plot.highlight_name, text_x, cy, 0.9 * fs, kInk, Align::Start, Align::Centre);
    }
  }
  return canvas.png();
}

}  // namespace sixmat::viz
