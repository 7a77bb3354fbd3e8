#include "contacts/moving_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sixmat {

void MovingIndex::begin_step(const State& state, const BlockLayout& layout, const CollisionRules& rules) {
  state_ = &state;
  layout_ = &layout;
  rules_ = &rules;
  built_.store(false, std::memory_order_relaxed);
}

void MovingIndex::ensure_built() const {
  if (built_.load(std::memory_order_acquire)) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (built_.load(std::memory_order_relaxed)) return;
  build();
  built_.store(true, std::memory_order_release);
}

void MovingIndex::build() const {
  const int n = state_->moving;
  const double* p = state_->p.data();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  int finite = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d x(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    if (!x.allFinite()) continue;
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    ++finite;
  }
  if (finite == 0) lo = hi = Eigen::Vector3d::Zero();
  // Cells of the contact range, larger when the box would need more than
  // about two cells per particle.
  const Eigen::Vector3d extent = hi - lo;
  h_ = 2.0;
  if (extent.allFinite()) {
    const double cap = 2.0 * finite + 8.0;
    for (;;) {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a) cells *= std::floor(extent[a] / h_) + 1.0;
      if (cells <= cap) break;
      h_ *= 2.0;
    }
    inv_h_ = 1.0 / h_;
    for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::floor(extent[a] * inv_h_)) + 1;
  } else {  // a box too wide for a double: one cell holds all
    h_ = std::numeric_limits<double>::infinity();
    inv_h_ = 0.0;
    dims_ = {1, 1, 1};
  }
  origin_ = lo;
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) *
                            static_cast<std::size_t>(dims_[2]);
  cell_start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cell_of_k(static_cast<std::size_t>(n), ~std::uint32_t{0});
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d x(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    if (!x.allFinite()) continue;
    const Cell c = cell_of(x);
    const auto ci = static_cast<std::uint32_t>(cell_index(c[0], c[1], c[2]));
    cell_of_k[static_cast<std::size_t>(k)] = ci;
    ++cell_start_[ci + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  ids_.assign(static_cast<std::size_t>(finite), 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int k = 0; k < n; ++k) {  // ascending k: each cell's ids ascend
    const std::uint32_t ci = cell_of_k[static_cast<std::size_t>(k)];
    if (ci != ~std::uint32_t{0}) ids_[fill[ci]++] = static_cast<std::uint32_t>(k);
  }
}

MovingIndex::Cell MovingIndex::cell_of(const Eigen::Vector3d& x) const {
  Cell c{};
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((x[a] - origin_[a]) * inv_h_);
    // NaN and points off the grid go to its nearest layer.
    c[a] = !(f >= 0.0) ? 0 : f >= dims_[a] - 1 ? dims_[a] - 1 : static_cast<int>(f);
  }
  return c;
}

double MovingIndex::sq_dist(int k, const Eigen::Vector3d& x) const {
  const double* p = state_->p.data() + 3 * static_cast<std::ptrdiff_t>(k);
  const double dx = p[0] - x[0], dy = p[1] - x[1], dz = p[2] - x[2];
  return dx * dx + dy * dy + dz * dz;
}

MovingParticle MovingIndex::found(int k, double d2) const {
  const int e = layout_->owner[static_cast<std::size_t>(k)];
  const EntitySlot& slot = layout_->entities[static_cast<std::size_t>(e)];
  MovingParticle out;
  out.index = k;
  out.distance_sq = d2;
  out.entity = e;
  out.entity_name = slot.name.c_str();
  out.part = slot.entity->part_name(k - slot.block.first);
  return out;
}

MovingParticle MovingIndex::nearest(const Eigen::Vector3d& x, Block exclude) const {
  if (count() == 0) return {};
  ensure_built();
  if (ids_.empty()) return {};
  const Cell c = cell_of(x);
  double best_d2 = std::numeric_limits<double>::infinity();
  int best = -1;
  const int max_shell = std::max({dims_[0], dims_[1], dims_[2]});
  for (int s = 0; s <= max_shell; ++s) {
    // The cells of shell s and beyond lie s - 1 whole cells from x's cell;
    // one cell less leaves room for rounding in cell_of.
    if (best >= 0 && s >= 3) {
      const double bound = (s - 2) * h_;
      if (bound * bound > best_d2) break;
    }
    for (int ix = std::max(0, c[0] - s); ix <= std::min(dims_[0] - 1, c[0] + s); ++ix) {
      for (int iy = std::max(0, c[1] - s); iy <= std::min(dims_[1] - 1, c[1] + s); ++iy) {
        const bool edge_xy = std::abs(ix - c[0]) == s || std::abs(iy - c[1]) == s;
        for (int iz = std::max(0, c[2] - s); iz <= std::min(dims_[2] - 1, c[2] + s); ++iz) {
          if (!edge_xy && std::abs(iz - c[2]) != s) continue;
          const std::size_t ci = cell_index(ix, iy, iz);
          for (std::uint32_t q = cell_start_[ci]; q < cell_start_[ci + 1]; ++q) {
            const int k = static_cast<int>(ids_[q]);
            if (exclude.contains(k)) continue;
            const double d2 = sq_dist(k, x);
            if (best < 0 ? !std::isnan(d2) : d2 < best_d2 || (d2 == best_d2 && k < best)) {
              best_d2 = d2;
              best = k;
            }
          }
        }
      }
    }
  }
  return best < 0 ? MovingParticle{} : found(best, best_d2);
}

void MovingIndex::gather(const Eigen::Vector3d& x, double r, Block exclude, std::vector<int>& out) const {
  if (count() == 0 || !(r > 0.0)) return;
  ensure_built();
  if (ids_.empty()) return;
  const double r2 = r * r;
  const double pad = r + 1e-9 * (h_ + r + x.cwiseAbs().maxCoeff());  // rounding of x +- r
  const Cell a = cell_of(x - Eigen::Vector3d::Constant(pad));
  const Cell b = cell_of(x + Eigen::Vector3d::Constant(pad));
  for (int ix = a[0]; ix <= b[0]; ++ix) {
    for (int iy = a[1]; iy <= b[1]; ++iy) {
      for (int iz = a[2]; iz <= b[2]; ++iz) {
        const std::size_t ci = cell_index(ix, iy, iz);
        for (std::uint32_t q = cell_start_[ci]; q < cell_start_[ci + 1]; ++q) {
          const int k = static_cast<int>(ids_[q]);
          if (!exclude.contains(k) && sq_dist(k, x) < r2) out.push_back(k);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
}

void MovingIndex::visit_within(const Eigen::Vector3d& x, double r, Block exclude, MovingVisitor& visitor) const {
  std::vector<int> ks;
  gather(x, r, exclude, ks);
  for (const int k : ks) visitor.visit(found(k, sq_dist(k, x)));
}

void MovingIndex::visit_contact_candidates(int i, MovingVisitor& visitor) const {
  if (i < 0 || i >= count()) return;
  const double* p = state_->p.data() + 3 * static_cast<std::ptrdiff_t>(i);
  const Eigen::Vector3d x(p[0], p[1], p[2]);
  std::vector<int> ks;
  gather(x, 2.0, Block{i, 1}, ks);
  for (const int k : ks) {
    const double d2 = sq_dist(k, x);
    if (d2 > 0.0 && rules_->moving_pair(*state_, i, k)) visitor.visit(found(k, d2));
  }
}

}  // namespace sixmat
