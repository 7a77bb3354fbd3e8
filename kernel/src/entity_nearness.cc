#include "entity_nearness.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sixmat {

void EntityNearness::init(int entities) {
  box_.assign(6 * static_cast<std::size_t>(entities), 0.0);
  near_.assign(entities, 0);
  was_near_.assign(entities, 0);
  order_.clear();
}

void EntityNearness::clear_boxes() {
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < near_.size(); ++e) {
    double* box = &box_[6 * e];
    for (int a = 0; a < 3; ++a) {
      box[a] = inf;
      box[3 + a] = -inf;
    }
  }
}

void EntityNearness::widen(int e, const double lo[3], const double hi[3], bool finite) {
  double* box = &box_[6 * static_cast<std::size_t>(e)];
  const double inf = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    box[a] = finite ? std::min(box[a], lo[a]) : -inf;
    box[3 + a] = finite ? std::max(box[3 + a], hi[a]) : inf;
  }
}

void EntityNearness::sweep(const CollisionRules& rules, double enter_gap, double leave_gap) {
  const int entities = static_cast<int>(near_.size());
  was_near_.swap(near_);
  std::fill(near_.begin(), near_.end(), 0);
  // Ties in lo x broken by index: the order is a function of the positions.
  // Boxes move little from step to step, so last step's order is sorted
  // again by insertion (near linear on a nearly sorted list; std::sort of
  // 1,100 entities was a third of this update in crowd_1000).
  auto before = [&](int a, int b) {
    const double xa = box_[6 * static_cast<std::size_t>(a)], xb = box_[6 * static_cast<std::size_t>(b)];
    return xa != xb ? xa < xb : a < b;
  };
  if (order_.empty()) {
    for (int e = 0; e < entities; ++e) {
      if (rules.meets_others(e)) order_.push_back(e);
    }
  }
  for (std::size_t k = 1; k < order_.size(); ++k) {
    const int e = order_[k];
    std::size_t j = k;
    for (; j > 0 && before(e, order_[j - 1]); --j) order_[j] = order_[j - 1];
    order_[j] = e;
  }
  auto threshold = [&](int e) { return was_near_[e] ? leave_gap : enter_gap; };
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const int e = order_[k];
    const double* be = &box_[6 * static_cast<std::size_t>(e)];
    for (std::size_t k2 = k + 1; k2 < order_.size(); ++k2) {
      const int f = order_[k2];
      const double* bf = &box_[6 * static_cast<std::size_t>(f)];
      if (bf[0] - be[3] >= leave_gap) break;  // every later box starts further right
      // Gap along z, then y, then x: boxes that overlap in x are mostly far
      // apart in z (a crowd in rows), and a gap past the larger threshold
      // on one axis settles the pair.
      double gap2 = 0.0;
      for (int a = 2; a >= 0 && gap2 < leave_gap * leave_gap; --a) {
        const double g = std::max({0.0, bf[a] - be[3 + a], be[a] - bf[3 + a]});
        gap2 += g * g;
      }
      const double te = threshold(e), tf = threshold(f);
      if (gap2 < te * te) near_[e] = 1;
      if (gap2 < tf * tf) near_[f] = 1;
    }
  }
}

std::size_t EntityNearness::bytes() const {
  return box_.capacity() * sizeof(double) + near_.capacity() + was_near_.capacity() +
         order_.capacity() * sizeof(int);
}

}  // namespace sixmat
