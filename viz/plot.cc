#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "annotations.h"
#include "canvas.h"
#include "palette.h"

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

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buf[48];
  const double r = std::round(v / step) * step;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(r) < 0.5 * step ? 0.0 : r);
  return buf;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo)) return out;
  const double step = nice_step((hi - lo) / std::max(1, target));
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
    out.push_back(k * step);
  return out;
}

void write_line_plot(const LinePlot& plot, const std::filesystem::path& file, int width,
                     int height) {
  Range xr, yr;
  for (const Series& s : plot.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) xr.add(s.x[k]), yr.add(s.y[k]);
    }
  }
  if (xr.empty())
    throw std::invalid_argument("nothing to plot for '" + plot.title + "': no finite points");
  if (xr.hi - xr.lo <= 0) xr.widen(0);
  yr.widen(0.06);

  Canvas canvas(width, height);
  cairo_t* cr = canvas.cr();
  const double fs = font_size(width, height);
  const double left = 5.8 * fs, right = width - 1.6 * fs, top = 3.4 * fs,
               bottom = height - 3.8 * fs;
  auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * (right - left); };
  auto py = [&](double y) { return bottom - (y - yr.lo) / (yr.hi - yr.lo) * (bottom - top); };

  canvas.text(plot.title, left, 1.1 * fs, 1.3 * fs, kInk, Align::Start, Align::Start, true);
  // Grid and ticks.
  const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, std::max(3, width / 140));
  const std::vector<double> yt = nice_ticks(yr.lo, yr.hi, std::max(3, height / 90));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0,
               ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  cairo_set_line_width(cr, 1.0);
  for (double x : xt) {
    canvas.set_colour(kGrid);
    cairo_move_to(cr, std::round(px(x)) + 0.5, top);
    cairo_line_to(cr, std::round(px(x)) + 0.5, bottom);
    cairo_stroke(cr);
    canvas.set_colour(kInk);
    cairo_move_to(cr, std::round(px(x)) + 0.5, bottom);
    cairo_line_to(cr, std::round(px(x)) + 0.5, bottom + 0.4 * fs);
    cairo_stroke(cr);
    canvas.text(tick_label(x, xstep), px(x), bottom + 0.6 * fs, 0.9 * fs, kInk, Align::Centre,
                Align::Start);
  }
  for (double y : yt) {
    canvas.set_colour(kGrid);
    cairo_move_to(cr, left, std::round(py(y)) + 0.5);
    cairo_line_to(cr, right, std::round(py(y)) + 0.5);
    cairo_stroke(cr);
    canvas.set_colour(kInk);
    cairo_move_to(cr, left - 0.4 * fs, std::round(py(y)) + 0.5);
    cairo_line_to(cr, left, std::round(py(y)) + 0.5);
    cairo_stroke(cr);
    canvas.text(tick_label(y, ystep), left - 0.6 * fs, py(y), 0.9 * fs, kInk, Align::End,
                Align::Centre);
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

  // Lines, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, std::max(1.5, 0.16 * fs));
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const Series& ser = plot.series[s];
    cairo_new_path(cr);
    bool pen = false;
    for (std::size_t k = 0; k < ser.x.size() && k < ser.y.size(); ++k) {
      if (!std::isfinite(ser.x[k]) || !std::isfinite(ser.y[k])) {
        pen = false;
        continue;
      }
      if (pen)
        cairo_line_to(cr, px(ser.x[k]), py(ser.y[k]));
      else
        cairo_move_to(cr, px(ser.x[k]), py(ser.y[k]));
      pen = true;
    }
    canvas.set_colour(series_colour(ser.colour >= 0 ? ser.colour : static_cast<int>(s)));
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  // Legend, top left inside the axes.
  if (!plot.series.empty()) {
    double w = 0;
    for (const Series& s : plot.series) w = std::max(w, canvas.text_width(s.name, 0.9 * fs));
    const double row = 1.4 * fs, pad = 0.6 * fs, swatch = 1.8 * fs;
    const double bw = pad + swatch + 0.5 * fs + w + pad,
                 bh = 2 * pad + row * (plot.series.size() - 1) + fs;
    const double x0 = left + 0.8 * fs, y0 = top + 0.8 * fs;
    canvas.rounded_rect(x0, y0, bw, bh, 0.4 * fs);
    canvas.set_colour({1, 1, 1}, 0.88);
    cairo_fill_preserve(cr);
    canvas.set_colour({0.7, 0.72, 0.76});
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (std::size_t s = 0; s < plot.series.size(); ++s) {
      const double cy = y0 + pad + 0.5 * fs + row * s;
      cairo_move_to(cr, x0 + pad, cy);
      cairo_line_to(cr, x0 + pad + swatch, cy);
      const Series& ser = plot.series[s];
      canvas.set_colour(series_colour(ser.colour >= 0 ? ser.colour : static_cast<int>(s)));
      cairo_set_line_width(cr, std::max(2.0, 0.2 * fs));
      cairo_stroke(cr);
      canvas.text(ser.name, x0 + pad + swatch + 0.5 * fs, cy, 0.9 * fs, kInk, Align::Start,
                  Align::Centre);
    }
  }
  canvas.write_png(file);
}

}  // namespace sixmat::viz
