#include "subject.h"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sixmat::conform {

namespace {

// The flat road of the runs: docs/model.md section 4's road, made 120 x 120 with
// its corner at (-30, -30), so that a turned or moved entity stays on it.
const Params kFlatRoad = {{"size", "[120, 120]"}, {"origin", "[-30.0, -30.0]"}};

// The entity's positions in its own coordinates (its initial state, 3 x n).
Eigen::Matrix3Xd local_positions(const Entity& entity) {
  const int n = entity.particle_count();
  EntityInit init;
  init.p0.setZero(3, n);
  init.m0.setZero(3, n);
  init.d.setZero(n);
  init.memory_is_position.assign(n, 0);
  entity.initial_state(init);
  return init.p0;
}

// Ry(yaw) applied to x as a placement applies it (docs/world_format.md).
Eigen::Vector3d turned(const Eigen::Vector3d& x, double yaw_degrees) {
  const double a = yaw_degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  return {c * x.x() + s * x.z(), x.y(), -s * x.x() + c * x.z()};
}

Eigen::Matrix3Xd turned_all(const Eigen::Matrix3Xd& x, double yaw_degrees) {
  Eigen::Matrix3Xd out(3, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) out.col(i) = turned(x.col(i), yaw_degrees);
  return out;
}

}  // namespace

std::string number_text(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

Params Subject::params_with(const std::string& key, const std::string& value) const {
  Params out;
  for (const auto& kv : options.set) {
    if (kv.first != key) out.push_back(kv);
  }
  out.emplace_back(key, value);
  return out;
}

Component Subject::create(const Params& params, bool check_ranges) const {
  return create_component(options.plugin, params, options.plugin_path, check_ranges);
}

testing::OneEntityWorld Subject::world(const Placement& at) const {
  testing::OneEntityWorld w;
  w.plugin = options.plugin;
  w.params = options.set;
  w.plugin_path = options.plugin_path;
  w.road = at.road;
  w.steps = options.steps;
  if (at.road == testing::Road::Flat) w.road_params = kFlatRoad;
  const Eigen::Matrix3Xd local = local_positions(*create().entity);
  const Eigen::Vector3d c = local.rowwise().mean();
  // The road's particles (the entity's placement does not move them).
  const Simulation probe = testing::load(w);
  const Eigen::Matrix3Xd road = probe.positions().rightCols(probe.particles() - probe.moving());
  // Where the centroid goes across the road: moved on the flat road, or
  // above a particle of Rough Road.
  Eigen::Vector3d target = c + at.offset;
  if (at.road == testing::Road::RoughRoad) target = road.col(at.road_particle);
  w.yaw = at.yaw;
  w.position = target - turned(c, at.yaw);
  w.position.y() = resting_height(turned_all(local, at.yaw), w.position, road);
  return w;
}

double resting_height(const Eigen::Matrix3Xd& turned_local, const Eigen::Vector3d& across,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& road) {
  // Particle i at height y_i + h and road particle j, dx and dz apart
  // across, touch when (y_i + h - y_j)^2 + dx^2 + dz^2 = kTouching^2: the
  // lowest h at which none is nearer is the largest of
  // y_j + sqrt(kTouching^2 - dx^2 - dz^2) - y_i.
  constexpr double kTouching = 2.0;  // contacts act within 2 (docs/model.md section 1.4)
  double h = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < turned_local.cols(); ++i) {
    const double x = turned_local(0, i) + across.x(), z = turned_local(2, i) + across.z();
    for (Eigen::Index j = 0; j < road.cols(); ++j) {
      const double dx = road(0, j) - x, dz = road(2, j) - z, flat = dx * dx + dz * dz;
      if (flat >= kTouching * kTouching) continue;
      h = std::max(h, road(1, j) + std::sqrt(kTouching * kTouching - flat) - turned_local(1, i));
    }
  }
  if (std::isfinite(h)) return h;
  // Over no road particle at all: its lowest particle level with the road's top, touching height above it.
  return road.row(1).maxCoeff() + kTouching - turned_local.row(1).minCoeff();
}

std::vector<Placement> placements() {
  using testing::Road;
  // Rough Road particle 30 a + q is particle q of ring a (plugins/terrain/README.md).
  return {
      {Road::Flat, 1, Eigen::Vector3d::Zero(), -1, 0.0},
      {Road::Flat, 2, Eigen::Vector3d(10.0, 0.0, -10.0), -1, 35.0},
      {Road::Flat, 3, Eigen::Vector3d(-15.0, 0.0, 20.0), -1, -120.0},
      {Road::RoughRoad, 1, Eigen::Vector3d::Zero(), 30 * 3 + 0, 0.0},
      {Road::RoughRoad, 2, Eigen::Vector3d::Zero(), 30 * 20 + 10, 90.0},
      {Road::RoughRoad, 3, Eigen::Vector3d::Zero(), 30 * 45 + 20, -45.0},
  };
}

std::string placement_name(const Placement& at) {
  return std::string(at.road == testing::Road::Flat ? "flat_road#" : "rough_road#") + std::to_string(at.index);
}

std::string placement_text(const testing::OneEntityWorld& w) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "at (%.4g, %.4g, %.4g) yaw %g", w.position.x(), w.position.y(), w.position.z(), w.yaw);
  return buf;
}

}  // namespace sixmat::conform
