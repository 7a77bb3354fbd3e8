// Bit-for-bit comparison of states, and the dense twin of a Simulation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sixmat/testing.h"

namespace sixmat::testing {

namespace {

bool same_double(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

std::string StateDifference::describe() const {
  if (same) return "";
  if (what == "size" || what == "step") {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s: %.17g against %.17g", what.c_str(), a, b);
    return buf;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s of particle %d (%c): %.17g against %.17g", what.c_str(), particle,
                "xyz"[component], a, b);
  return buf;
}

StateDifference compare_columns(const std::string& what, const Eigen::Ref<const Eigen::Matrix3Xd>& a,
                                const Eigen::Ref<const Eigen::Matrix3Xd>& b) {
  StateDifference d;
  if (a.cols() != b.cols()) {
    d.same = false;
    d.what = "size";
    d.a = static_cast<double>(a.cols());
    d.b = static_cast<double>(b.cols());
    return d;
  }
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (same_double(a(k, i), b(k, i))) continue;
      d.same = false;
      d.what = what;
      d.particle = static_cast<int>(i);
      d.component = k;
      d.a = a(k, i);
      d.b = b(k, i);
      return d;
    }
  }
  return d;
}

bool same_bits(const Eigen::Ref<const Eigen::Matrix3Xd>& a, const Eigen::Ref<const Eigen::Matrix3Xd>& b) {
  return compare_columns("", a, b).same;
}

StateDifference compare_states(const Simulation& a, const Simulation& b) {
  if (a.step_count() != b.step_count()) {
    StateDifference d;
    d.same = false;
    d.what = "step";
    d.a = static_cast<double>(a.step_count());
    d.b = static_cast<double>(b.step_count());
    return d;
  }
  StateDifference d = compare_columns("p", a.positions(), b.positions());
  if (d.same) d = compare_columns("v", a.velocities(), b.velocities());
  if (d.same) d = compare_columns("m", a.memory(), b.memory());
  return d;
}

DenseScene dense_scene(Simulation& sim) {
  DenseScene s;
  s.p = sim.positions();
  s.v = sim.velocities();
  s.m = sim.memory();
  s.p0 = sim.initial_positions();
  s.d = sim.damping();
  s.moving = sim.moving();
  s.time_step = sim.time_step();
  s.collide_entities = sim.collide_entities();
  s.step = sim.step_count();
  for (int e = 0; e < static_cast<int>(sim.entities().size()); ++e) {
    const ComponentInfo& c = sim.entities()[e];
    s.entities.push_back({&sim.entity_object(e), Block{c.first, c.count}, c.name});
  }
  return s;
}

DenseTwin::DenseTwin(Simulation& sim, Rows rows) : DenseTwin(dense_scene(sim), rows) {}

double max_relative_deviation(const Simulation& sim, const DenseTwin& dense) {
  return max_relative_deviation(sim.positions(), dense);
}

double worst_dense_deviation(Simulation& sim, std::int64_t steps) {
  DenseTwin dense(sim);
  double worst = 0.0;
  for (std::int64_t s = 0; s < steps; ++s) {
    sim.step(1);
    dense.step();
    worst = std::max(worst, max_relative_deviation(sim, dense));
  }
  return worst;
}

}  // namespace sixmat::testing
