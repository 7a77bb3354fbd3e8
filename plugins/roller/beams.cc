#include "beams.h"

#include "vec.h"

namespace sixmat::roller {

BeamSet beam_set(const Eigen::Vector3d& p40, const Eigen::Vector3d& p78) {
  const Eigen::Vector3d a = p78 - p40;
  const Eigen::Vector3d y(0.0, 20.0, 0.0);
  const Eigen::Vector3d n = norm(cross(a, y));
  const Eigen::Vector3d n_planar(3.0 * n.x(), n.y(), 3.0 * n.z());  // n~
  const Eigen::Vector3d front_lever(9.0 * n.x(), 20.0, 9.0 * n.z());
  const Eigen::Vector3d side_lever(7.0 * n.x(), 20.0, 7.0 * n.z());
  BeamSet b;
  b.origin[kLeftFront] = p40;
  b.r[kLeftFront] = cross(front_lever, a);
  b.origin[kLeftSide] = p40;
  b.r[kLeftSide] = cross(side_lever, a + n_planar);
  b.origin[kRightFront] = p78;
  b.r[kRightFront] = cross(front_lever, a);
  b.origin[kRightSide] = p78;
  b.r[kRightSide] = cross(side_lever, a - n_planar);
  return b;
}

BeamHits look(const BeamSet& beams, const TerrainQueries& terrain, double radius) {
  BeamHits hits{};
  for (int k = 0; k < kBeamCount; ++k) {
    // Negation is exact, so the query's test is the model's test to the bit.
    hits[k] = terrain.any_near_half_line(beams.origin[k], -beams.r[k], radius);
  }
  return hits;
}

Goal decide(const BeamHits& hits) {
  const bool front_missing = !hits[kLeftFront] || !hits[kRightFront];
  const bool left_side_missing = !hits[kLeftSide];
  const bool right_side_missing = !hits[kRightSide];
  if (front_missing) return {-1, -1};
  if (left_side_missing && right_side_missing) return {-1, -1};
  if (left_side_missing) return {0, -1};
  if (right_side_missing) return {-1, 0};
  return {1, 1};
}

}  // namespace sixmat::roller
