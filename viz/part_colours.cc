#include "part_colours.h"

namespace sixmat::viz {

namespace {

// Hues apart from each other, from the muted terrain and from the beams'
// green and red; mid-light, so that a part can be darker or lighter.
constexpr Rgb kEntityHues[] = {
    {0.95, 0.56, 0.16},  // orange
    {0.16, 0.42, 0.74},  // blue
    {0.58, 0.40, 0.74},  // violet
    {0.09, 0.60, 0.56},  // teal
    {0.89, 0.47, 0.76},  // pink
    {0.74, 0.74, 0.13},  // olive
    {0.55, 0.34, 0.29},  // brown
    {0.35, 0.35, 0.45},  // slate
};
constexpr int kHues = sizeof kEntityHues / sizeof kEntityHues[0];

// Part k's shade of its entity's hue: the first as it is, then darker and
// lighter by turns, further each round.
constexpr double kShades[] = {0.0, -0.45, 0.5, -0.7, 0.72, -0.25, 0.3, -0.85};
constexpr int kShadeCount = sizeof kShades / sizeof kShades[0];

}  // namespace

Rgb entity_part_colour(int entity, int part) {
  const Rgb hue = kEntityHues[((entity % kHues) + kHues) % kHues];
  const double t = kShades[((part % kShadeCount) + kShadeCount) % kShadeCount];
  return t < 0 ? darken(hue, -t) : lighten(hue, t);
}

std::pair<std::string, Rgb> PartColours::of(int entity, const std::string& name,
                                            const std::string& species) {
  if (!by_entity_ || entity < 0) return {species, species_colour(species)};
  auto it = part_.find({entity, species});
  if (it == part_.end()) it = part_.emplace(std::pair{entity, species}, parts_of_[entity]++).first;
  return {name + ": " + species, entity_part_colour(entity, it->second)};
}

}  // namespace sixmat::viz
