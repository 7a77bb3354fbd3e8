#include "palette.h"

#include <cstdint>

namespace sixmat::viz {

Rgb mix(Rgb a, Rgb b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

bool is_terrain_species(std::string_view species) { return species == "terrain"; }

namespace {

// A qualitative palette chosen to stay apart from the muted terrain and from
// the beam colours; saturated enough to read as shaded balls.
constexpr Rgb kQualitative[] = {
    {0.17, 0.50, 0.72},  // blue
    {0.58, 0.40, 0.74},  // violet
    {0.09, 0.60, 0.56},  // teal
    {0.89, 0.47, 0.76},  // pink
    {0.55, 0.34, 0.29},  // brown
    {0.74, 0.74, 0.13},  // olive
    {0.35, 0.35, 0.45},  // slate
    {0.90, 0.60, 0.00},  // amber
};
constexpr int kQualitativeCount = sizeof kQualitative / sizeof kQualitative[0];

std::uint32_t fnv1a(std::string_view s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

}  // namespace

Rgb species_colour(std::string_view species) {
  if (is_terrain_species(species)) return {0.72, 0.71, 0.66};
  if (ends_with(species, "_body")) return {0.95, 0.56, 0.16};   // orange
  if (ends_with(species, "_leg")) return {0.78, 0.12, 0.22};    // crimson
  if (ends_with(species, "_wheel")) return {0.16, 0.42, 0.74};  // blue
  if (ends_with(species, "_axle")) return {0.96, 0.77, 0.18};   // gold
  return kQualitative[fnv1a(species) % kQualitativeCount];
}

Rgb series_colour(int k) {
  constexpr Rgb kSeries[] = {
      {0.48, 0.16, 0.56},  // plum
      {0.09, 0.55, 0.52},  // teal
      {0.85, 0.37, 0.01},  // burnt orange
      {0.17, 0.40, 0.75},  // blue
      {0.80, 0.15, 0.45},  // raspberry
      {0.40, 0.55, 0.10},  // moss
      {0.45, 0.30, 0.20},  // umber
      {0.30, 0.30, 0.30},  // graphite
  };
  constexpr int n = sizeof kSeries / sizeof kSeries[0];
  return kSeries[((k % n) + n) % n];
}

Rgb overlay_colour(bool hit) { return hit ? Rgb{0.10, 0.72, 0.25} : Rgb{0.92, 0.12, 0.12}; }

}  // namespace sixmat::viz
