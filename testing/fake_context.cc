// A StepContext over a test's own copy of a world's state, with the world's
// real terrain grid: React and Remember called as the kernel calls them.
#include "sixmat/testing.h"

namespace sixmat::testing {

FakeContext::FakeContext(const Simulation& sim, int entity)
    : p(sim.positions()),
      v(sim.velocities()),
      m(sim.memory()),
      p0(sim.initial_positions()),
      moving(sim.moving()),
      step(sim.step_count()),
      time_step(sim.time_step()),
      terrain_(&sim.terrain_queries()),
      moving_queries_(&sim.moving_queries()) {
  const ComponentInfo& c = sim.entities().at(entity);
  block = {c.first, c.count};
}

StepContext FakeContext::context() const {
  const WorldView world(p.data(), v.data(), m.data(), p0.data(), p.cols(), moving);
  return StepContext(world, block, terrain_, step, time_step, moving_queries_);
}

Eigen::Matrix3Xd FakeContext::react(Entity& entity) const {
  Eigen::Matrix3Xd r = Eigen::Matrix3Xd::Zero(3, block.count);
  entity.react(context(), MutableColumns(r.data(), 3, block.count));
  return r;
}

Eigen::Matrix3Xd FakeContext::remember(Entity& entity) const {
  Eigen::Matrix3Xd m_next = m.middleCols(block.first, block.count);
  entity.remember(context(), MutableColumns(m_next.data(), 3, block.count));
  return m_next;
}

}  // namespace sixmat::testing
