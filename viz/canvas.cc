#include "canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "file_write.h"

namespace sixmat::viz {

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 32767 || height > 32767) {
    throw std::invalid_argument("picture size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside 1..32767 pixels");
  }
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw std::invalid_argument("cannot make a " + std::to_string(width) + " x " +
                                std::to_string(height) + " picture: " + why);
  }
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

std::string Canvas::png() const {
  cairo_surface_flush(surface_);
  std::string bytes;
  const cairo_status_t st = cairo_surface_write_to_png_stream(
      surface_,
      [](void* to, const unsigned char* data, unsigned int size) {
        static_cast<std::string*>(to)->append(reinterpret_cast<const char*>(data), size);
        return CAIRO_STATUS_SUCCESS;
      },
      &bytes);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cannot encode the picture: ") + cairo_status_to_string(st));
  }
  return bytes;
}

void Canvas::write_png(const std::filesystem::path& file) const {
  const std::string bytes = png();
  write_file_durably(file, bytes);
}

void Canvas::set_colour(Rgb c, double alpha) const {
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
}

static void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double Canvas::text_width(const std::string& text, double size, bool bold) const {
  select_font(cr_, size, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, text.c_str(), &ext);
  return ext.x_advance;
}

void Canvas::text(const std::string& text, double x, double y, double size, Rgb colour, Align h,
                  Align v, bool bold) const {
  select_font(cr_, size, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, text.c_str(), &ext);
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  double dx = 0, dy = 0;
  if (h == Align::Centre) dx = -0.5 * ext.x_advance;
  if (h == Align::End) dx = -ext.x_advance;
  // Capital height is about 0.72 of the em for DejaVu Sans.
  if (v == Align::Start) dy = 0.72 * size;
  if (v == Align::Centre) dy = 0.36 * size;
  set_colour(colour);
  cairo_move_to(cr_, x + dx, y + dy);
  cairo_show_text(cr_, text.c_str());
}

void Canvas::rounded_rect(double x, double y, double w, double h, double r) const {
  const double pi = 3.14159265358979323846;
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x + w - r, y + r, r, -0.5 * pi, 0);
  cairo_arc(cr_, x + w - r, y + h - r, r, 0, 0.5 * pi);
  cairo_arc(cr_, x + r, y + h - r, r, 0.5 * pi, pi);
  cairo_arc(cr_, x + r, y + r, r, pi, 1.5 * pi);
  cairo_close_path(cr_);
}

void Canvas::ball(double x, double y, double r, Rgb c, double contrast, bool outline) const {
  const double two_pi = 6.28318530717958647692;
  cairo_new_path(cr_);
  cairo_arc(cr_, x, y, r, 0, two_pi);
  if (r < 1.5 || contrast <= 0) {
    set_colour(c);
    cairo_fill(cr_);
    return;
  }
  // Light from the upper left: the inner circle sits off centre towards it.
  cairo_pattern_t* pat = cairo_pattern_create_radial(x - 0.38 * r, y - 0.42 * r, 0.04 * r, x, y, r);
  const Rgb hi = lighten(c, 0.80 * contrast), mid = lighten(c, 0.12 * contrast);
  const Rgb rim = darken(c, 0.38 * contrast);
  cairo_pattern_add_color_stop_rgb(pat, 0.0, hi.r, hi.g, hi.b);
  cairo_pattern_add_color_stop_rgb(pat, 0.40, mid.r, mid.g, mid.b);
  cairo_pattern_add_color_stop_rgb(pat, 0.78, c.r, c.g, c.b);
  cairo_pattern_add_color_stop_rgb(pat, 1.0, rim.r, rim.g, rim.b);
  cairo_set_source(cr_, pat);
  if (outline) {
    cairo_fill_preserve(cr_);
    set_colour(darken(c, 0.6), 0.45);
    cairo_set_line_width(cr_, std::max(0.5, 0.04 * r));
    cairo_stroke(cr_);
  } else {
    cairo_fill(cr_);
  }
  cairo_pattern_destroy(pat);
}

double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  if (f < 1.5) return p;
  if (f < 3.5) return 2 * p;
  if (f < 7.5) return 5 * p;
  return 10 * p;
}

}  // namespace sixmat::viz
