#include "memory_report.h"

namespace sixmat {

MemoryReport memory_report(const World& world) {
  MemoryReport r;
  const State& st = world.state;
  const std::size_t moving = static_cast<std::size_t>(st.moving);
  const std::size_t statics = static_cast<std::size_t>(st.size() - st.moving);
  // p, v, m, p0 (3 doubles each) and d for every particle; the six 3 x moving
  // next-state and force buffers for moving ones only (state.h).
  const std::size_t column = 4 * 3 * sizeof(double) + sizeof(double);
  r.moving_bytes = moving * (column + 6 * 3 * sizeof(double)) + world.layout.owner.capacity() * sizeof(int) +
                   world.bonds.bytes() + world.collisions.bytes() + world.contacts.bytes();
  r.static_bytes = statics * column + world.grid.bytes();
  r.per_moving = moving ? static_cast<double>(r.moving_bytes) / static_cast<double>(moving) : 0.0;
  r.per_static = statics ? static_cast<double>(r.static_bytes) / static_cast<double>(statics) : 0.0;
  return r;
}

}  // namespace sixmat
