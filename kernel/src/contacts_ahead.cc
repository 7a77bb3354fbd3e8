// ContactCandidates' work ahead (contacts.h): what the next update() would
// do for a piece's rows, done by the step that computes their new positions
// while they are in cache. In a crowd most entities are far from every
// other, so most of the broad phase is theirs alone and leaves the update
// with little to rebuild, often nothing (then it runs no job at all).
#include "contacts.h"

namespace sixmat {

void ContactCandidates::begin_ahead(int pieces) {
  prescan_ready_ = false;
  if (static_cast<int>(scans_.size()) < pieces) scans_.resize(pieces);
  if (static_cast<int>(ahead_.size()) < pieces) ahead_.resize(pieces);
  for (int k = 0; k < pieces; ++k) {
    AheadWork& w = ahead_[k];
    w.entry_change = w.terrain_rebuilt = w.moving_rebuilt = 0;
  }
  prescan_pieces_ = pieces;
}

void ContactCandidates::ahead(const State& state, const double* p_next, const CollisionRules& rules,
                              const TerrainGrid& grid, int piece, int e0, int e1, int r0, int r1) {
  AheadWork& work = ahead_[piece];
  const BlockLayout& layout = rules.layout();
  const std::uint8_t* with_terrain = rules.with_terrain_rows();
  const double terrain_limit2 = terrain_limit_sq();
  for (int e = e0; e < e1; ++e) {
    const Block b = layout.entities[e].block;
    if (scan_terrain_) {
      for (int i = b.first; i < b.first + b.count; ++i) {
        const double* x = p_next + 3 * static_cast<std::size_t>(i);
        if (with_terrain[i] != 0 && moved(x, terrain_ref_.data() + 3 * static_cast<std::size_t>(i), terrain_limit2)) {
          rebuild_terrain_row(grid, x, static_cast<std::uint32_t>(i), work.entry_change);
          ++work.terrain_rebuilt;
        }
      }
    }
    // An entity in the grid has partners anywhere (and its particles are
    // binned there, which is shared): the update rebuilds its rows.
    if (scan_moving_ && rules.has_own(e) && !gridded(rules, e)) {
      rebuild_own_rows_ahead(state, p_next, rules, b, work);
    }
  }
  scan_block(p_next, rules, r0, r1, scans_[piece]);
}

// The stale moving rows of an entity outside the grid, as list_moving and
// the rebuild chunks would make them: its rows find partners only within the
// entity, and their edits go to its own rows. Not when a stale row still
// holds a partner of another entity (kept from when the entity was in the
// grid): dropping it would edit another piece's row, whose new position may
// not be known yet. The update rebuilds such an entity's rows.
void ContactCandidates::rebuild_own_rows_ahead(const State& state, const double* p_next,
                                               const CollisionRules& rules, Block b, AheadWork& work) {
  const std::uint8_t* meets_moving = rules.meets_moving_rows();
  const double moving_limit2 = moving_limit_sq();
  work.stale.clear();
  for (int i = b.first; i < b.first + b.count; ++i) {
    const std::size_t c = 3 * static_cast<std::size_t>(i);
    if (meets_moving[i] != 0 && moved(p_next + c, moving_ref_.data() + c, moving_limit2)) {
      work.stale.push_back(static_cast<std::uint32_t>(i));
    }
  }
  if (work.stale.empty()) return;
  for (const std::uint32_t i : work.stale) {
    for (const std::uint32_t j : moving_rows_[i]) {
      if (!b.contains(static_cast<int>(j))) return;
    }
  }
  for (const std::uint32_t i : work.stale) moving_stale_[i] = 1;
  std::size_t old_entries = 0, new_entries = 0;
  work.edits.clear();
  for (const std::uint32_t i : work.stale) {
    old_entries += moving_rows_[i].size();
    moving_ref_.col(i) = Eigen::Vector3d(p_next[3 * i], p_next[3 * i + 1], p_next[3 * i + 2]);
    rebuild_row(state, p_next, rules, i, work.edits);
    new_entries += moving_rows_[i].size();
  }
  apply_edits(work.edits, old_entries, new_entries);
  for (const std::uint32_t i : work.stale) moving_stale_[i] = 0;
  work.entry_change += static_cast<std::int64_t>(new_entries) - static_cast<std::int64_t>(old_entries);
  work.moving_rebuilt += static_cast<std::int64_t>(work.stale.size());
}

void ContactCandidates::accept_ahead() {
  std::int64_t change = 0;
  for (int k = 0; k < prescan_pieces_; ++k) {
    const AheadWork& w = ahead_[k];
    change += w.entry_change;
    terrain_rebuilds_ += w.terrain_rebuilt;
    moving_rebuilds_ += w.moving_rebuilt;
  }
  entries_ = static_cast<std::size_t>(static_cast<std::int64_t>(entries_) + change);
  prescan_ready_ = true;
}

}  // namespace sixmat
