// Spatial queries over the moving particles (every entity's), at the
// start-of-step positions React and Remember see. The kernel answers them
// from a grid over the moving particles, built on the first query of a step.
#pragma once

#include <Eigen/Core>

#include "sixmat/state_view.h"

namespace sixmat {

/// A moving particle a query found.
struct MovingParticle {
  int index = -1;                ///< global index; -1: none found
  double distance_sq = 0.0;      ///< |p_index - x|^2, as dx*dx + dy*dy + dz*dz
  int entity = -1;               ///< entity index, in the world's order
  const char* entity_name = "";  ///< the entity's name in the world file
  const char* part = "";         ///< Entity::part_name of the particle
};

/// Visitor for MovingQueries' visits, called once per particle found.
class MovingVisitor {
 public:
  virtual void visit(const MovingParticle& found) = 0;

 protected:
  ~MovingVisitor() = default;
};

/// Queries over all moving particles of the world. Thread-safe and
/// deterministic: every method is const, results come in ascending global
/// index and never depend on the thread count.
class MovingQueries {
 public:
  /// Number of moving particles.
  virtual int count() const = 0;

  /// The moving particle nearest to x by |p_k - x|^2 (ties go to the lowest
  /// index), leaving out the particles of `exclude` (pass ctx.block to skip
  /// the caller's own; a block of count 0 leaves out none). index = -1 when
  /// there is none.
  virtual MovingParticle nearest(const Eigen::Vector3d& x, Block exclude) const = 0;

  /// Calls visitor for every moving particle k outside `exclude` with
  /// |p_k - x|^2 < r * r, in ascending global index.
  virtual void visit_within(const Eigen::Vector3d& x, double r, Block exclude,
                            MovingVisitor& visitor) const = 0;

  /// Calls visitor, in ascending global index, for every moving particle j
  /// the contact term C of particle i (a global moving index) sums this step
  /// with a nonzero weight: c_ij = 1 and 0 < |p_j - p_i|^2 < 4. They are the
  /// pairs of i's row in this step's broad phase that can act (its rows hold
  /// more, which add exactly zero and depend on when rows were rebuilt, so
  /// they are not listed). Nothing for an i outside [0, count()).
  virtual void visit_contact_candidates(int i, MovingVisitor& visitor) const = 0;

 protected:
  ~MovingQueries() = default;
};

}  // namespace sixmat
