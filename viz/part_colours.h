// Colours of entity particles by entity and part: each entity its own hue,
// each of its parts its own shade of it ("worm: inchworm_body" and
// "worm: inchworm_leg" apart, and both apart from "snake: snake_body"), so
// that two entities of one plugin, or two plugins' "body" parts, never look
// alike and an entity's head shows against its tail. In worlds of more
// entities than hues read apart, parts are coloured by species alone.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "palette.h"

namespace sixmat::viz {

/// Entities up to which each has its own colour (and legend rows).
inline constexpr std::size_t kColoursPerEntityUpTo = 12;

class PartColours {
 public:
  /// For a world of `entities` entities.
  explicit PartColours(std::size_t entities) : by_entity_(entities <= kColoursPerEntityUpTo) {}

  /// The legend label and colour of the particles of species `species`
  /// ("inchworm_body") of entity number `entity` (named `name`).
  std::pair<std::string, Rgb> of(int entity, const std::string& name, const std::string& species);

 private:
  bool by_entity_;
  std::map<std::pair<int, std::string>, int> part_;  // (entity, species) -> its shade
  std::map<int, int> parts_of_;                      // entity -> parts so far
};

/// The colour of part `part` (0, 1, ...: in order of first appearance) of entity number `entity`.
Rgb entity_part_colour(int entity, int part);

}  // namespace sixmat::viz
