#include "entity_faults.h"

namespace sixmat {

void EntityFaults::raise(const World& world, const char* hook, const char* value) const {
  const std::string step = "step " + std::to_string(world.step_count + 1) + ": ";
  for (std::size_t e = 0; e < thrown_.size(); ++e) {
    if (thrown_[e].empty()) continue;
    const EntitySlot& slot = world.layout.entities[e];
    throw SimulationError(step + "entity '" + slot.name + "' (plugin " + slot.plugin + "): " + hook +
                          " threw: " + thrown_[e]);
  }
  for (const int i : non_finite_) {
    if (i >= 0) throw SimulationError(step + world.layout.describe(i) + ": " + value + " is not finite");
  }
}

}  // namespace sixmat
