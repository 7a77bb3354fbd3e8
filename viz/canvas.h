// A Cairo image surface with the drawing helpers pictures and plots share:
// text with alignment, rounded boxes, shaded balls, PNG output.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <string>

#include "palette.h"

namespace sixmat::viz {

enum class Align { Start, Centre, End };

class Canvas {
 public:
  /// A white-cleared ARGB image of width x height pixels; throws std::invalid_argument
  /// for sizes Cairo cannot hold.
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Writes the image as PNG; throws std::runtime_error naming the file on failure.
  /// Writes the picture as PNG (support/file_write.h: atomically, never
  /// through a link nor over a special file).
  void write_png(const std::filesystem::path& file) const;
  /// The picture as PNG bytes.
  std::string png() const;

  void set_colour(Rgb c, double alpha = 1.0) const;
  /// Draws `text` so that (x, y) is its anchor: h along the line, v across it
  /// (Start = top, Centre = middle of the capitals, End = baseline).
  void text(const std::string& text, double x, double y, double size, Rgb colour,
            Align h = Align::Start, Align v = Align::End, bool bold = false) const;
  double text_width(const std::string& text, double size, bool bold = false) const;
  void rounded_rect(double x, double y, double w, double h, double r) const;
  /// A ball as a disc with a radial gradient lit from the upper left; contrast
  /// 0 gives a flat disc, 1 full shading. Tiny discs are drawn flat.
  void ball(double x, double y, double r, Rgb colour, double contrast, bool outline) const;

 private:
  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

/// A "nice" step (1, 2 or 5 times a power of ten) close to `raw` (> 0).
double nice_step(double raw);

}  // namespace sixmat::viz
