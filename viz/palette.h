// Colours of pictures and plots: one per part (species), muted terrain, and a
// qualitative series for tracks and plot lines.
#pragma once

#include <string_view>

namespace sixmat::viz {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// a (t = 0) to b (t = 1).
Rgb mix(Rgb a, Rgb b, double t);
inline Rgb lighten(Rgb c, double t) { return mix(c, {1, 1, 1}, t); }
inline Rgb darken(Rgb c, double t) { return mix(c, {0, 0, 0}, t); }

/// True for the species static terrain particles carry ("terrain").
bool is_terrain_species(std::string_view species);

/// Colour of a species "<plugin>_<part>": known parts (body, leg, wheel, axle)
/// have fixed colours, anything else a stable one picked by the name's hash.
Rgb species_colour(std::string_view species);

/// The k-th colour of the series used for tracks and plot lines.
Rgb series_colour(int k);

/// Hit (green) and miss (red) colours of overlay lines such as Roller's beams.
Rgb overlay_colour(bool hit);

}  // namespace sixmat::viz
