// The moving queries (sixmat/moving_queries.h) at the start-of-step state:
// a uniform grid over the moving particles, built by the first query of a
// step (from any thread, once) so that worlds that never ask pay nothing but
// begin_step's few stores. The grid's content depends only on the positions.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "contacts/collision_rules.h"
#include "core/blocks.h"
#include "core/state.h"
#include "sixmat/moving_queries.h"

namespace sixmat {

class MovingIndex final : public MovingQueries {
 public:
  /// Points the queries at this state (its p holds the start-of-step
  /// positions until the next begin_step) and drops the grid of the last
  /// step. Called before React runs on any thread.
  void begin_step(const State& state, const BlockLayout& layout, const CollisionRules& rules);

  int count() const override { return state_ ? state_->moving : 0; }
  MovingParticle nearest(const Eigen::Vector3d& x, Block exclude) const override;
  void visit_within(const Eigen::Vector3d& x, double r, Block exclude, MovingVisitor& visitor) const override;
  void visit_contact_candidates(int i, MovingVisitor& visitor) const override;

 private:
  using Cell = std::array<int, 3>;
  void ensure_built() const;
  void build() const;
  Cell cell_of(const Eigen::Vector3d& x) const;  // clamped into the grid
  std::size_t cell_index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(ix) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(iy)) *
               static_cast<std::size_t>(dims_[2]) +
           static_cast<std::size_t>(iz);
  }
  double sq_dist(int k, const Eigen::Vector3d& x) const;
  MovingParticle found(int k, double d2) const;
  // Ascending global indices k outside exclude with |p_k - x|^2 < r^2.
  void gather(const Eigen::Vector3d& x, double r, Block exclude, std::vector<int>& out) const;

  const State* state_ = nullptr;
  const BlockLayout* layout_ = nullptr;
  const CollisionRules* rules_ = nullptr;

  // The grid of the step, made by build() under mutex_.
  mutable std::mutex mutex_;
  mutable std::atomic<bool> built_{false};
  mutable Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  mutable double h_ = 2.0, inv_h_ = 0.5;
  mutable Cell dims_{0, 0, 0};
  mutable std::vector<std::uint32_t> cell_start_;  // (cells + 1) offsets into ids_
  mutable std::vector<std::uint32_t> ids_;         // finite particles by cell, ascending within each
};

}  // namespace sixmat
