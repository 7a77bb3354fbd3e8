// Scenes from trajectory frames: a frame's particles, the first frame's
// terrain and each entity's centroid path up to the frame.
#pragma once

#include <string>
#include <vector>

#include "scene.h"
#include "xyz_reader.h"

namespace sixmat::viz {

/// Centroid paths of the entities in a trajectory, one point per frame added.
class FrameTracks {
 public:
  /// Appends each entity's centroid in `frame` (entities named by the reader).
  void add(const XyzReader& reader, const XyzFrame& frame);
  /// The tracks as scene tracks, named after the reader's entity names.
  std::vector<Track> tracks(const XyzReader& reader) const;
  /// Every point of every track (3 x n), for fitting cameras.
  Eigen::Matrix3Xd all_points() const;

 private:
  std::vector<std::vector<Eigen::Vector3d>> points_;  // by entity index
};

/// The frame's moving particles plus the reader's terrain, tracks as given,
/// subtitle "step S, t = T".
Scene scene_of_frame(const XyzReader& reader, const XyzFrame& frame, const std::string& title,
                     std::vector<Track> tracks = {});

}  // namespace sixmat::viz
