// Brute-force moving queries: a scan of every moving particle, the formulas
// of moving_queries.h written out. The dense twin hands this to React.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sixmat/plugin_api.h"

namespace sixmat::testing {

/// An entity as the brute-force queries name it.
struct MovingOwner {
  const Entity* entity = nullptr;
  Block block;
  std::string name;
};

class BruteForceMoving final : public MovingQueries {
 public:
  /// p: 3 x N positions, moving particles first; owners: the entities in
  /// order, covering [0, moving); c: N x N row-major 0/1 (c_ij). All are
  /// read, not copied: they must outlive this object.
  BruteForceMoving(const Eigen::Matrix3Xd& p, int moving, const std::vector<MovingOwner>& owners,
                   const std::vector<std::uint8_t>& c);
  int count() const override { return moving_; }
  MovingParticle nearest(const Eigen::Vector3d& x, Block exclude) const override;
  void visit_within(const Eigen::Vector3d& x, double r, Block exclude, MovingVisitor& visitor) const override;
  void visit_contact_candidates(int i, MovingVisitor& visitor) const override;

 private:
  MovingParticle found(int k, double d2) const;
  double sq_dist(int k, const Eigen::Vector3d& x) const;

  const Eigen::Matrix3Xd& p_;
  int moving_;
  const std::vector<MovingOwner>& owners_;
  const std::vector<std::uint8_t>& c_;
};

}  // namespace sixmat::testing
