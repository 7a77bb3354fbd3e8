// What a picture shows, independent of where it came from (a trajectory frame
// or a live simulation): particles with their species, entity tracks and overlay
// lines, plus the texts around them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "palette.h"
#include "sixmat/plugin_api.h"

namespace sixmat::viz {

/// An entity's centroid path, oldest point first.
struct Track {
  std::string name;         // the entity's name, for the legend
  Eigen::Matrix3Xd points;  // (3 x n)
  int colour = 0;           // index into series_colour
};

struct Scene {
  Eigen::Matrix3Xd pos;                    // particle centres (3 x n), unit balls (docs/model.md section 1)
  std::vector<int> species;                // index into species_names (n)
  std::vector<std::string> species_names;  // "worm: inchworm_body", "terrain", ... (legend labels)
  std::vector<Rgb> species_colours;        // the colour of each (species_names' order)
  std::vector<Track> tracks;
  std::vector<OverlayLine> overlays;  // drawn hit / miss coloured (Roller's beams)
  std::string title;                  // top-left, bold
  std::string subtitle;               // under the title ("step 2000, t = 20")

  int size() const { return static_cast<int>(pos.cols()); }
  /// Index of `name` in species_names, added when new (coloured `colour`,
  /// or else by species_colour(name)).
  int species_index(const std::string& name);
  int species_index(const std::string& name, Rgb colour);
  /// The colour of species s.
  Rgb colour_of(int s) const {
    return static_cast<std::size_t>(s) < species_colours.size() ? species_colours[s] : species_colour(species_names[s]);
  }
  /// Appends particles (3 x n) all of one species.
  void add_particles(const Eigen::Matrix3Xd& p, int species_id);
};

}  // namespace sixmat::viz
