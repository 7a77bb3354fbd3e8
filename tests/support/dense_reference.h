// The dense twin (sixmat/testing/dense_twin.h, installed with the SDK) of a
// kernel World, for the engine's own tests: DenseReference copies the world's
// state and shares its entity objects, as DenseTwin does for a Simulation.
#pragma once

#include "world/world.h"
#include "sixmat/testing/dense_twin.h"

namespace sixmat::testing {

/// The scene of a kernel World now.
inline DenseScene dense_scene(const World& world) {
  DenseScene s;
  s.p = world.state.p;
  s.v = world.state.v;
  s.m = world.state.m;
  s.p0 = world.state.p0;
  s.d = world.state.d;
  s.moving = world.moving();
  s.time_step = world.settings.time_step;
  s.collide_entities = world.settings.collide_entities;
  s.step = world.step_count;
  for (const EntitySlot& slot : world.layout.entities) s.entities.push_back({slot.entity.get(), slot.block, slot.name});
  return s;
}

class DenseReference : public DenseTwin {
 public:
  explicit DenseReference(const World& world, Rows rows = Rows::Moving) : DenseTwin(dense_scene(world), rows) {}
};

inline double max_relative_deviation(const World& world, const DenseTwin& dense) {
  return max_relative_deviation(world.state.p, dense);
}

}  // namespace sixmat::testing
