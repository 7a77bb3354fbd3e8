// c as a rule (model.md sections 1 and 4): per moving particle, what it may
// collide with; the owning entity decides pairs within itself.
#pragma once

#include <cstdint>
#include <vector>

#include "blocks.h"
#include "state.h"

namespace sixmat {

class CollisionRules {
 public:
  /// Reads each entity's filter; collide_entities is the world setting.
  void build(const State& state, const BlockLayout& layout, bool collide_entities);

  /// c_ij for a moving i and a moving j != i (evaluated at candidate rebuilds).
  bool moving_pair(const State& state, int i, int j) const;
  /// c_ij for a moving i and any static j.
  bool with_terrain(int i) const { return terrain_[i] != 0; }
  /// True when i can collide with some moving particle at all.
  bool may_hit_moving(int i) const { return may_hit_moving_[i] != 0; }
  bool any_may_hit_moving() const { return any_moving_; }

 private:
  const BlockLayout* layout_ = nullptr;
  bool collide_entities_ = true;
  std::vector<std::uint8_t> terrain_;         // (moving) filter: terrain
  std::vector<std::uint8_t> other_;           // (moving) filter: other entities, world setting applied
  std::vector<std::uint8_t> may_hit_moving_;  // (moving) other_ or own entity has more than one particle
  bool any_moving_ = false;
};

}  // namespace sixmat
