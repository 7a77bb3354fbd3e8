#include "sixmat/testing/brute_force_moving.h"

#include <cmath>

namespace sixmat::testing {

BruteForceMoving::BruteForceMoving(const Eigen::Matrix3Xd& p, int moving, const std::vector<MovingOwner>& owners,
                                   const std::vector<std::uint8_t>& c)
    : p_(p), moving_(moving), owners_(owners), c_(c) {}

double BruteForceMoving::sq_dist(int k, const Eigen::Vector3d& x) const {
  const double dx = p_(0, k) - x.x(), dy = p_(1, k) - x.y(), dz = p_(2, k) - x.z();
  return dx * dx + dy * dy + dz * dz;
}

MovingParticle BruteForceMoving::found(int k, double d2) const {
  MovingParticle out;
  out.index = k;
  out.distance_sq = d2;
  for (std::size_t e = 0; e < owners_.size(); ++e) {
    if (!owners_[e].block.contains(k)) continue;
    out.entity = static_cast<int>(e);
    out.entity_name = owners_[e].name.c_str();
    out.part = owners_[e].entity->part_name(k - owners_[e].block.first);
  }
  return out;
}

MovingParticle BruteForceMoving::nearest(const Eigen::Vector3d& x, Block exclude) const {
  // Strict "<" while scanning ascending keeps the lowest index on ties.
  int best_k = -1;
  double best = 0.0;
  for (int k = 0; k < moving_; ++k) {
    if (exclude.contains(k)) continue;
    const double d2 = sq_dist(k, x);
    if (!std::isnan(d2) && (best_k < 0 || d2 < best)) {
      best = d2;
      best_k = k;
    }
  }
  return best_k < 0 ? MovingParticle{} : found(best_k, best);
}

void BruteForceMoving::visit_within(const Eigen::Vector3d& x, double r, Block exclude, MovingVisitor& visitor) const {
  const double r2 = r * r;
  if (!(r > 0.0)) return;
  for (int k = 0; k < moving_; ++k) {
    const double d2 = sq_dist(k, x);
    if (!exclude.contains(k) && d2 < r2) visitor.visit(found(k, d2));
  }
}

void BruteForceMoving::visit_contact_candidates(int i, MovingVisitor& visitor) const {
  if (i < 0 || i >= moving_) return;
  const std::size_t n = static_cast<std::size_t>(p_.cols());
  const Eigen::Vector3d x = p_.col(i);
  for (int j = 0; j < moving_; ++j) {
    const double d2 = sq_dist(j, x);
    if (j != i && c_[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)] != 0 && d2 > 0.0 && d2 < 4.0) {
      visitor.visit(found(j, d2));
    }
  }
}

}  // namespace sixmat::testing
