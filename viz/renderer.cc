#include "renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "annotations.h"
#include "canvas.h"
#include "palette.h"

namespace sixmat::viz {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr Rgb kSkyTop{0.985, 0.985, 0.995};
constexpr Rgb kSkyBottom{0.84, 0.87, 0.91};

/// Something drawn in depth order: a particle or a piece of a track.
struct Item {
  enum Kind : std::uint8_t { Ground, Body, Segment, Start } kind;
  double key;   // nearness plus the kind's bias (model units)
  double x, y;  // picture position of a particle's centre
  int index;    // particle; for tracks the track
  int point;    // tracks: the segment's first point
};

// Depth biases: entity balls are drawn over terrain balls up to 3 units nearer
// (they rest on and dip into the terrain), and over their own track; a track
// is drawn over the terrain it runs across (it lies at the centroid height,
// above the terrain's balls). Bigger depth gaps win: an entity behind or
// under the road is hidden by it.
constexpr double kBodyBias = 3.0;
constexpr double kTrackBias = 1.5;

void paint_background(const Canvas& canvas) {
  cairo_t* cr = canvas.cr();
  cairo_pattern_t* pat = cairo_pattern_create_linear(0, 0, 0, canvas.height());
  cairo_pattern_add_color_stop_rgb(pat, 0, kSkyTop.r, kSkyTop.g, kSkyTop.b);
  cairo_pattern_add_color_stop_rgb(pat, 1, kSkyBottom.r, kSkyBottom.g, kSkyBottom.b);
  cairo_set_source(cr, pat);
  cairo_paint(cr);
  cairo_pattern_destroy(pat);
}

/// A run of track segments (items of kind Segment, in drawing order): a light
/// casing under all of them first, so that joints show no seams.
void draw_segments(const Canvas& canvas, const Camera& cam, const Scene& scene, const Item* first,
                   const Item* last, double width) {
  cairo_t* cr = canvas.cr();
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (int pass = 0; pass < 2; ++pass) {
    // Butt-ended casings: a later run's casing must not cut into the line
    // already drawn up to their common point.
    cairo_set_line_cap(cr, pass == 0 ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
    for (const Item* it = first; it != last; ++it) {
      const Track& t = scene.tracks[it->index];
      const Eigen::Vector2d a = cam.project(t.points.col(it->point));
      const Eigen::Vector2d b = cam.project(t.points.col(it->point + 1));
      cairo_new_path(cr);
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
      if (pass == 0) {
        canvas.set_colour({1, 1, 1}, 0.85);  // keeps the line readable on any terrain
        cairo_set_line_width(cr, width + 3.0);
      } else {
        canvas.set_colour(series_colour(t.colour));
        cairo_set_line_width(cr, width);
      }
      cairo_stroke(cr);
    }
  }
}

/// Where a track starts: a ring.
void draw_track_start(const Canvas& canvas, const Camera& cam, const Track& track, double width) {
  cairo_t* cr = canvas.cr();
  const Eigen::Vector2d s = cam.project(track.points.col(0));
  cairo_new_path(cr);
  cairo_arc(cr, s.x(), s.y(), 1.6 * width + 2, 0, kTwoPi);
  canvas.set_colour({1, 1, 1});
  cairo_fill_preserve(cr);
  canvas.set_colour(series_colour(track.colour));
  cairo_set_line_width(cr, std::max(1.5, 0.6 * width));
  cairo_stroke(cr);
}

void draw_overlay(const Canvas& canvas, const Camera& cam, const OverlayLine& line, double width) {
  cairo_t* cr = canvas.cr();
  const Eigen::Vector2d a = cam.project(Eigen::Vector3d(line.from[0], line.from[1], line.from[2]));
  const Eigen::Vector2d b = cam.project(Eigen::Vector3d(line.to[0], line.to[1], line.to[2]));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_new_path(cr);
  cairo_move_to(cr, a.x(), a.y());
  cairo_line_to(cr, b.x(), b.y());
  canvas.set_colour({0.05, 0.05, 0.08}, 0.45);
  cairo_set_line_width(cr, width + 2.0);
  cairo_stroke_preserve(cr);
  const Rgb c = overlay_colour(line.hit != 0);
  canvas.set_colour(c);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  // The far end: a dot, so the beam's direction reads at a glance.
  cairo_new_path(cr);
  cairo_arc(cr, b.x(), b.y(), 1.3 * width + 1, 0, kTwoPi);
  canvas.set_colour(c);
  cairo_fill_preserve(cr);
  canvas.set_colour({0.05, 0.05, 0.08}, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

}  // namespace

std::vector<Eigen::Vector3d> overlay_samples(const Scene& scene) {
  std::vector<Eigen::Vector3d> out;
  for (const OverlayLine& o : scene.overlays) {
    const Eigen::Vector3d a(o.from[0], o.from[1], o.from[2]), b(o.to[0], o.to[1], o.to[2]);
    if (!a.allFinite() || !b.allFinite()) continue;
    for (int k = 0; k <= 8; ++k) out.push_back(a + (k / 8.0) * (b - a));
  }
  return out;
}

Eigen::Matrix3Xd scene_content(const Scene& scene, bool with_terrain) {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < scene.size(); ++k) {
    if (with_terrain || !is_terrain_species(scene.species_names[scene.species[k]])) {
      pts.push_back(scene.pos.col(k));
    }
  }
  for (const Track& t : scene.tracks) {
    for (Eigen::Index k = 0; k < t.points.cols(); ++k) pts.push_back(t.points.col(k));
  }
  for (const OverlayLine& o : scene.overlays) {
    pts.emplace_back(o.from[0], o.from[1], o.from[2]);
    pts.emplace_back(o.to[0], o.to[1], o.to[2]);
  }
  Eigen::Matrix3Xd out(3, pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) out.col(k) = pts[k];
  return out;
}

void draw_scene(Canvas& canvas, const Scene& scene, const Camera& cam, const RenderOptions& opt) {
  if (canvas.width() != cam.width() || canvas.height() != cam.height()) {
    throw std::invalid_argument("draw_scene: canvas and camera sizes differ");
  }
  const double r = cam.scale();  // unit balls, in pixels
  std::vector<char> terrain_species(scene.species_names.size());
  for (std::size_t s = 0; s < terrain_species.size(); ++s) {
    terrain_species[s] = is_terrain_species(scene.species_names[s]);
  }
  std::vector<Item> items;
  double n0 = std::numeric_limits<double>::infinity(),
         n1 = -n0;  // terrain's nearness range, for the haze
  int particles = 0;
  for (int k = 0; k < scene.size(); ++k) {
    const bool is_ground = terrain_species[scene.species[k]];
    if (is_ground && !opt.terrain) continue;
    const Eigen::Vector3d p = scene.pos.col(k);
    const Eigen::Vector2d q = cam.project(p);
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
    if (q.x() + r < 0 || q.x() - r > cam.width() || q.y() + r < 0 || q.y() - r > cam.height())
      continue;
    const double n = cam.nearness(p);
    if (is_ground) n0 = std::min(n0, n), n1 = std::max(n1, n);
    items.push_back({is_ground ? Item::Ground : Item::Body, n + (is_ground ? 0.0 : kBodyBias),
                     q.x(), q.y(), k, 0});
    ++particles;
  }
  if (particles == 0) {
    throw NothingToDraw("nothing to draw in view " + cam.describe() + ": none of the " +
                        std::to_string(scene.size()) + " particles falls inside the picture");
  }
  if (opt.tracks) {
    for (std::size_t t = 0; t < scene.tracks.size(); ++t) {
      const Eigen::Matrix3Xd& pts = scene.tracks[t].points;
      if (pts.cols() == 0) continue;
      items.push_back(
          {Item::Start, cam.nearness(pts.col(0)) + kTrackBias, 0, 0, static_cast<int>(t), 0});
      for (Eigen::Index k = 0; k + 1 < pts.cols(); ++k) {
        const double n = cam.nearness(0.5 * (pts.col(k) + pts.col(k + 1)));
        items.push_back(
            {Item::Segment, n + kTrackBias, 0, 0, static_cast<int>(t), static_cast<int>(k)});
      }
    }
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.index != b.index ? a.index < b.index : a.point < b.point;
  });

  paint_background(canvas);
  // Terrain is muted: pale, low contrast, and fading into the background with
  // distance (a depth cue that also shows the road's height from above).
  const Rgb haze = mix(kSkyTop, kSkyBottom, 0.5);
  const double line = std::clamp(0.22 * r, 1.5, 4.0);
  std::vector<char> shown(scene.species_names.size(), 0);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Item& it = items[k];
    switch (it.kind) {
      case Item::Ground: {
        const double t = n1 > n0 ? (it.key - n0) / (n1 - n0) : 1.0;
        const Rgb base = scene.colour_of(scene.species[it.index]);
        canvas.ball(it.x, it.y, r, mix(haze, base, 0.45 + 0.55 * t), 0.45, false);
        shown[scene.species[it.index]] = 1;
        break;
      }
      case Item::Body:
        canvas.ball(it.x, it.y, r, scene.colour_of(scene.species[it.index]),
                    1.0, true);
        shown[scene.species[it.index]] = 1;
        break;
      case Item::Start:
        draw_track_start(canvas, cam, scene.tracks[it.index], line);
        break;
      case Item::Segment: {
        std::size_t end = k + 1;
        while (end < items.size() && items[end].kind == Item::Segment) ++end;
        draw_segments(canvas, cam, scene, &items[k], items.data() + end, line);
        k = end - 1;
        break;
      }
    }
  }
  for (const OverlayLine& o : scene.overlays) draw_overlay(canvas, cam, o, std::max(2.5, line));

  draw_titles(canvas, scene);
  if (opt.legend) {
    std::vector<Eigen::Vector2d> occupied, subject;
    occupied.reserve(items.size());
    for (const Item& it : items) {
      if (it.kind == Item::Ground) occupied.emplace_back(it.x, it.y);
      if (it.kind == Item::Body) subject.emplace_back(it.x, it.y);
    }
    for (const Track& t : scene.tracks) {
      for (Eigen::Index k = 0; k < t.points.cols(); ++k)
        occupied.push_back(cam.project(t.points.col(k)));
    }
    for (const Eigen::Vector3d& x : overlay_samples(scene)) subject.push_back(cam.project(x));
    draw_legend(canvas, scene, shown, opt.tracks, occupied, r, subject, opt.steady_legend);
  }
  if (opt.annotations) draw_view_annotations(canvas, cam);
}

void write_picture(const Scene& scene, const Camera& camera, const std::filesystem::path& file,
                   const RenderOptions& options) {
  Canvas canvas(camera.width(), camera.height());
  draw_scene(canvas, scene, camera, options);
  canvas.write_png(file);
}

}  // namespace sixmat::viz
