// The broad phase for C: per moving particle, the candidates j that pass the
// collision rule and lie within 2 + skin, kept as Verlet lists. Every pair with
// c_ij = 1 closer than 2 is a candidate (model.md section 1; issue 2, item 5).
#pragma once

#include <cstdint>
#include <vector>

#include "collision_rules.h"
#include "state.h"
#include "terrain_grid.h"
#include "thread_pool.h"

namespace sixmat {

class ContactCandidates {
 public:
  /// skin > 0: candidates are kept within 2 + skin of a particle.
  void init(const State& state, double skin);

  /// Brings the lists up to date for the current positions. A particle's
  /// terrain row is rebuilt once it has moved 0.9 skin from where the row was
  /// built (terrain never moves); the moving rows are rebuilt together once
  /// any moving particle has moved 0.45 skin (two particles close at most 0.9 skin).
  void update(const State& state, const CollisionRules& rules, const TerrainGrid& grid,
              ThreadPool& pool);

  const std::vector<std::uint32_t>& moving_row(int i) const { return moving_rows_[i]; }
  const std::vector<std::uint32_t>& terrain_row(int i) const { return terrain_rows_[i]; }
  double skin() const { return skin_; }
  /// Candidate entries over all rows (pairs whose distance is computed per step).
  std::size_t entries() const { return entries_; }
  std::size_t bytes() const;
  std::int64_t terrain_rebuilds() const { return terrain_rebuilds_; }
  std::int64_t moving_rebuilds() const { return moving_rebuilds_; }

 private:
  void rebuild_moving(const State& state, const CollisionRules& rules, ThreadPool& pool);
  void count_entries();

  double skin_ = 0.5;
  bool first_ = true;
  Eigen::Matrix3Xd terrain_ref_;  // (3 x moving) position when each terrain row was built
  Eigen::Matrix3Xd moving_ref_;   // (3 x moving) positions at the last moving rebuild
  std::vector<std::vector<std::uint32_t>> terrain_rows_;  // (moving) ascending global j
  std::vector<std::vector<std::uint32_t>> moving_rows_;   // (moving) ascending global j
  std::vector<std::uint8_t> stale_;                       // (moving) scratch flags
  std::size_t entries_ = 0;  // candidates over all rows, kept current by update()
  std::int64_t terrain_rebuilds_ = 0;
  std::int64_t moving_rebuilds_ = 0;
};

/// C for moving rows [begin, end): contact.col(i) = sum_j c_ij (p_j - p_i) min(0, 1 - 4 / |p_j - p_i|^2)
/// over the candidates in ascending j (moving ones first: they have the lower
/// indices); a coincident pair contributes zero.
void compute_contact_forces(const ContactCandidates& contacts, const State& state, int begin,
                            int end, Eigen::Matrix3Xd& contact);

}  // namespace sixmat
