#include "annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "palette.h"

namespace sixmat::viz {

namespace {

constexpr Rgb kInk{0.13, 0.14, 0.17};
constexpr Rgb kGreyInk{0.35, 0.37, 0.42};
constexpr double kTwoPi = 2 * std::numbers::pi;

std::string format_length(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g %s", x, x == 1.0 ? "unit" : "units");
  return buf;
}

std::string view_caption(const Camera& cam) {
  char buf[160];
  const ViewAngles a = cam.angles();
  if (cam.name() == "top") return "top view, looking down -y";
  if (cam.name() == "side") return "side view, looking along +x";
  const char* name = cam.name() == "three_quarter" ? "three-quarter view" : "view";
  std::snprintf(buf, sizeof buf, "%s, yaw %g\u00b0, pitch %g\u00b0", name, a.yaw, a.pitch);
  return buf;
}

}  // namespace

double font_size(int width, int height) {
  return std::clamp(std::min(width, height) / 46.0, 9.0, 26.0);
}

void draw_titles(const Canvas& canvas, const Scene& scene) {
  const double fs = font_size(canvas.width(), canvas.height());
  const double pad = 0.9 * fs;
  double y = pad;
  if (!scene.title.empty()) {
    canvas.text(scene.title, pad, y, 1.35 * fs, kInk, Align::Start, Align::Start, true);
    y += 1.9 * fs;
  }
  if (!scene.subtitle.empty())
    canvas.text(scene.subtitle, pad, y, fs, kGreyInk, Align::Start, Align::Start);
}

namespace {

struct LegendEntry {
  enum Kind { Ball, Line } kind;
  Rgb colour;
  std::string label;
  bool muted;
};

std::vector<LegendEntry> legend_entries(const Scene& scene, const std::vector<char>& shown,
                                        bool tracks) {
  std::vector<LegendEntry> entries;
  // Entity species first, terrain last.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < scene.species_names.size(); ++s) {
      const bool ground = is_terrain_species(scene.species_names[s]);
      if (s >= shown.size() || !shown[s] || ground != (pass == 1)) continue;
      entries.push_back({LegendEntry::Ball, scene.colour_of(static_cast<int>(s)),
                         scene.species_names[s], ground});
    }
  }
  if (tracks) {
    for (const Track& t : scene.tracks) {
      entries.push_back({LegendEntry::Line, series_colour(t.colour), "track of " + t.name, false});
    }
  }
  if (!scene.overlays.empty()) {
    entries.push_back({LegendEntry::Line, overlay_colour(true), "beam hits terrain", false});
    entries.push_back({LegendEntry::Line, overlay_colour(false), "beam misses", false});
  }
  return entries;
}

LegendLayout layout_of(const Canvas& canvas, const Scene& scene,
                       const std::vector<LegendEntry>& entries) {
  LegendLayout out;
  if (entries.empty()) return out;
  const double fs = font_size(canvas.width(), canvas.height());
  const double row = 1.55 * fs, swatch = 1.6 * fs, pad = 0.7 * fs;
  double text_w = 0;
  for (const LegendEntry& e : entries) text_w = std::max(text_w, canvas.text_width(e.label, fs));
  const double w = pad + swatch + 0.6 * fs + text_w + pad;
  const double h = 2 * pad + row * (entries.size() - 1) + fs;
  const double m = 0.9 * fs, W = canvas.width(), H = canvas.height();
  const double below_titles =
      (scene.title.empty() ? 0 : 1.9 * fs) + (scene.subtitle.empty() ? 0 : 1.5 * fs);
  out.width = w, out.height = h;
  out.corners[0] = {W - w - m, m};
  out.corners[1] = {W - w - m, H - h - 3.6 * fs};
  out.corners[2] = {m, m + below_titles + 0.4 * fs};
  out.corners[3] = {m, H - h - 7.5 * fs};
  return out;
}

}  // namespace

LegendLayout legend_layout(const Canvas& canvas, const Scene& scene, const std::vector<char>& shown,
                           bool tracks) {
  return layout_of(canvas, scene, legend_entries(scene, shown, tracks));
}

std::size_t covered(const Eigen::Vector2d& corner, double width, double height,
                    const std::vector<Eigen::Vector2d>& points, double radius) {
  std::size_t n = 0;
  const double cx = corner.x(), cy = corner.y();
  for (const Eigen::Vector2d& q : points) {
    n += q.x() >= cx - radius && q.x() <= cx + width + radius && q.y() >= cy - radius &&
         q.y() <= cy + height + radius;
  }
  return n;
}

void draw_legend(const Canvas& canvas, const Scene& scene, const std::vector<char>& shown,
                 bool tracks, const std::vector<Eigen::Vector2d>& occupied, double radius,
                 const std::vector<Eigen::Vector2d>& subject, bool steady) {
  const std::vector<LegendEntry> entries = legend_entries(scene, shown, tracks);
  if (entries.empty()) return;
  const LegendLayout layout = layout_of(canvas, scene, entries);
  const double fs = font_size(canvas.width(), canvas.height());
  const double row = 1.55 * fs, swatch = 1.6 * fs, pad = 0.7 * fs;
  const double w = layout.width, h = layout.height;
  // The corner hiding the fewest subject points, then the fewest others.
  int best = 0;
  std::pair<std::size_t, std::size_t> best_count{static_cast<std::size_t>(-1), 0};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d corner = layout.corners[c];
    if (corner.y() < 0 || corner.x() < 0) continue;
    const std::pair<std::size_t, std::size_t> n{
        covered(corner, w, h, subject, radius), steady ? 0 : covered(corner, w, h, occupied, radius)};
    if (n < best_count) best = c, best_count = n;
  }
  const double x0 = layout.corners[best].x(), y0 = layout.corners[best].y();
  cairo_t* cr = canvas.cr();
  canvas.rounded_rect(x0, y0, w, h, 0.5 * fs);
  canvas.set_colour({1, 1, 1}, 0.82);
  cairo_fill_preserve(cr);
  canvas.set_colour({0.6, 0.62, 0.68}, 0.8);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const double cy = y0 + pad + 0.5 * fs + row * k;
    const double cx = x0 + pad + 0.5 * swatch;
    if (e.kind == LegendEntry::Ball) {
      canvas.ball(cx, cy, 0.55 * fs, e.colour, e.muted ? 0.45 : 1.0, !e.muted);
    } else {
      cairo_new_path(cr);
      cairo_move_to(cr, cx - 0.5 * swatch, cy);
      cairo_line_to(cr, cx + 0.5 * swatch, cy);
      canvas.set_colour(e.colour);
      cairo_set_line_width(cr, std::max(2.0, 0.22 * fs));
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
    }
    canvas.text(e.label, x0 + pad + swatch + 0.6 * fs, cy, fs, kInk, Align::Start, Align::Centre);
  }
}

void draw_view_annotations(const Canvas& canvas, const Camera& cam) {
  const double fs = font_size(canvas.width(), canvas.height());
  cairo_t* cr = canvas.cr();
  // Axes: x red, y green, z blue, as the camera sees them.
  const double len = 2.4 * fs;
  const double ox = 0.9 * fs + len + 0.8 * fs, oy = canvas.height() - 2.4 * fs - len;
  const char* names[3] = {"x", "y", "z"};
  const Rgb colours[3] = {{0.82, 0.16, 0.16}, {0.12, 0.58, 0.20}, {0.16, 0.32, 0.80}};
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
    const double dx = axis.dot(cam.right()) * len, dy = -axis.dot(cam.up()) * len;
    const double reach = std::hypot(dx, dy);
    canvas.set_colour(colours[a]);
    cairo_set_line_width(cr, std::max(1.5, 0.14 * fs));
    cairo_new_path(cr);
    if (reach < 0.25 * len) {
      // Along the line of sight: a dot when it points at the viewer, a cross when away.
      const double rr = 0.35 * fs;
      cairo_arc(cr, ox, oy, rr, 0, kTwoPi);
      cairo_stroke(cr);
      if (axis.dot(cam.eye()) > 0) {
        cairo_arc(cr, ox, oy, 0.3 * rr, 0, kTwoPi);
        cairo_fill(cr);
      } else {
        cairo_move_to(cr, ox - 0.7 * rr, oy - 0.7 * rr);
        cairo_line_to(cr, ox + 0.7 * rr, oy + 0.7 * rr);
        cairo_move_to(cr, ox + 0.7 * rr, oy - 0.7 * rr);
        cairo_line_to(cr, ox - 0.7 * rr, oy + 0.7 * rr);
        cairo_stroke(cr);
      }
      canvas.text(names[a], ox + 0.6 * fs, oy + 0.6 * fs, 0.9 * fs, colours[a], Align::Start,
                  Align::Centre, true);
      continue;
    }
    const double ux = dx / reach, uy = dy / reach, head = 0.45 * fs;
    cairo_move_to(cr, ox, oy);
    cairo_line_to(cr, ox + dx, oy + dy);
    cairo_stroke(cr);
    cairo_move_to(cr, ox + dx, oy + dy);
    cairo_line_to(cr, ox + dx - head * ux - 0.5 * head * uy, oy + dy - head * uy + 0.5 * head * ux);
    cairo_line_to(cr, ox + dx - head * ux + 0.5 * head * uy, oy + dy - head * uy - 0.5 * head * ux);
    cairo_close_path(cr);
    cairo_fill(cr);
    canvas.text(names[a], ox + dx + 0.55 * fs * ux, oy + dy + 0.55 * fs * uy, 0.9 * fs, colours[a],
                Align::Centre, Align::Centre, true);
  }
  canvas.text(view_caption(cam), 0.9 * fs, canvas.height() - 0.9 * fs, 0.9 * fs, kGreyInk);

  // Scale bar: a round length about a sixth of the picture wide.
  const double world = nice_step(canvas.width() / 6.0 / cam.scale());
  const double px = world * cam.scale();
  const double x1 = canvas.width() - 1.2 * fs, x0 = x1 - px, y = canvas.height() - 1.6 * fs;
  canvas.set_colour(kInk);
  cairo_set_line_width(cr, std::max(1.5, 0.12 * fs));
  cairo_new_path(cr);
  cairo_move_to(cr, x0, y - 0.35 * fs);
  cairo_line_to(cr, x0, y);
  cairo_line_to(cr, x1, y);
  cairo_line_to(cr, x1, y - 0.35 * fs);
  cairo_stroke(cr);
  canvas.text(format_length(world), 0.5 * (x0 + x1), y - 0.55 * fs, 0.9 * fs, kInk, Align::Centre,
              Align::End);
}

}  // namespace sixmat::viz
