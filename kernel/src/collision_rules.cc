#include "collision_rules.h"

namespace sixmat {

namespace {

// Which particles of an entity collide with some other particle of it. The
// rule is asked pair by pair, so only entities up to kScanLimit particles are
// scanned; larger ones are assumed to (which only costs candidate searches).
std::vector<std::uint8_t> own_collisions(const State& state, const EntitySlot& slot) {
  constexpr int kScanLimit = 2048;
  const int n = slot.block.count;
  std::vector<std::uint8_t> own(n, n > 1 ? 1 : 0);
  if (n > kScanLimit) return own;
  const ConstColumns p0 = WorldView::local(state.view().p0, slot.block);
  for (int i = 0; i < n; ++i) {
    own[i] = 0;
    for (int j = 0; j < n && !own[i]; ++j) own[i] = j != i && slot.entity->collides_own(i, j, p0);
  }
  return own;
}

}  // namespace

void CollisionRules::build(const State& state, const BlockLayout& layout, bool collide_entities) {
  layout_ = &layout;
  collide_entities_ = collide_entities;
  const int n = layout.moving;
  terrain_.assign(n, 0);
  other_.assign(n, 0);
  may_hit_moving_.assign(n, 0);
  any_moving_ = false;
  const bool several = layout.entities.size() > 1;
  for (const EntitySlot& slot : layout.entities) {
    const std::vector<std::uint8_t> own = own_collisions(state, slot);
    for (int i = 0; i < slot.block.count; ++i) {
      const CollisionFilter f = slot.entity->collision_filter(i);
      const int g = slot.block.global(i);
      terrain_[g] = f.terrain;
      other_[g] = f.other_entities && collide_entities && several;
      may_hit_moving_[g] = other_[g] || own[i];
      any_moving_ = any_moving_ || may_hit_moving_[g];
    }
  }
}

bool CollisionRules::moving_pair(const State& state, int i, int j) const {
  const int oi = layout_->owner[i], oj = layout_->owner[j];
  if (oi != oj) return other_[i] != 0;
  const EntitySlot& slot = layout_->entities[oi];
  const ConstColumns p0 = WorldView::local(state.view().p0, slot.block);
  return slot.entity->collides_own(i - slot.block.first, j - slot.block.first, p0);
}

}  // namespace sixmat
