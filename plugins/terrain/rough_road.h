// Rough Road (model.md section 4): 60 rings of 30 static particles, and its
// progress measure along the polyline through the ring centres.
#pragma once

#include <Eigen/Core>
#include <array>

#include "sixmat/plugin_api.h"

namespace sixmat::terrains {

inline constexpr int kRoughRoadRings = 60;
inline constexpr int kRoughRoadPerRing = 30;
inline constexpr int kRoughRoadCount = kRoughRoadRings * kRoughRoadPerRing;  // 1800

/// Centre of ring a: model.md section 4's p0 formula without its last (q) term.
Eigen::Vector3d rough_road_centre(int a);

/// p0 of local particle i (0 <= i < 1800), a = i div 30, q = i mod 30.
Eigen::Vector3d rough_road_point(int i);

class RoughRoad final : public Terrain {
 public:
  RoughRoad();
  long long particle_count() const override { return kRoughRoadCount; }
  void positions(MutableColumns p) const override;
  bool has_progress() const override { return true; }
  /// along: position of x's nearest point on the centre polyline, in rings
  /// (segment index + fraction, 0 .. 59); lateral: distance to that point.
  Progress progress(const Eigen::Vector3d& x) const override;
  const char* progress_unit() const override { return "rings"; }

 private:
  std::array<Eigen::Vector3d, kRoughRoadRings> centre_;
};

}  // namespace sixmat::terrains
