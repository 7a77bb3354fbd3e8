// The dense twin of docs/model.md section 1: b and c as literal N x N 0/1 matrices
// built from the entities' rules (docs/model.md section 4's composition), and each
// step evaluated row by row over every j. Nothing here may share code with
// the kernel's fast paths (bonds, contacts, terrain grid): it is their oracle.
// It includes only the public headers, so it is installed with the SDK.
#include "sixmat/testing/dense_twin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sixmat::testing {

namespace {

// |x|^2 summed left to right, as docs/model.md section 1 prescribes.
double squared_norm(double x, double y, double z) { return x * x + y * y + z * z; }

}  // namespace

// ---------------------------------------------------------------------------
// BruteForceTerrain: queries.h's formulas, scanning k ascending.

BruteForceTerrain::BruteForceTerrain(const Eigen::Matrix3Xd& p, int first, int count)
    : p_(p), first_(first), count_(count) {}

int BruteForceTerrain::nearest(const Eigen::Vector3d& x) const {
  // Strict "<" while scanning ascending keeps the lowest index on ties. The
  // first particle is taken unconditionally, so some index is returned even
  // when every squared distance overflows to infinity.
  int best_k = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int k = first_; k < first_ + count_; ++k) {
    const double d2 = squared_norm(p_(0, k) - x.x(), p_(1, k) - x.y(), p_(2, k) - x.z());
    if (best_k < 0 || d2 < best) {
      best = d2;
      best_k = k;
    }
  }
  return best_k;
}

bool BruteForceTerrain::any_within(const Eigen::Vector3d& x, double r) const {
  const double r2 = r * r;
  for (int k = first_; k < first_ + count_; ++k) {
    if (squared_norm(p_(0, k) - x.x(), p_(1, k) - x.y(), p_(2, k) - x.z()) < r2) return true;
  }
  return false;
}

bool BruteForceTerrain::any_near_half_line(const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                                           double r) const {
  // queries.h: q = p_k - o, u_hat = u / |u|; a hit has q . u > 0 and
  // |q - (q . u_hat) u_hat|^2 < r * r.
  const double len = std::sqrt(squared_norm(u.x(), u.y(), u.z()));
  const double ux = u.x() / len, uy = u.y() / len, uz = u.z() / len;
  const double r2 = r * r;
  for (int k = first_; k < first_ + count_; ++k) {
    const double qx = p_(0, k) - o.x(), qy = p_(1, k) - o.y(), qz = p_(2, k) - o.z();
    if (!(qx * u.x() + qy * u.y() + qz * u.z() > 0.0)) continue;
    const double proj = qx * ux + qy * uy + qz * uz;
    const double ex = qx - proj * ux, ey = qy - proj * uy, ez = qz - proj * uz;
    if (squared_norm(ex, ey, ez) < r2) return true;
  }
  return false;
}

void BruteForceTerrain::visit_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                  TerrainVisitor& visitor) const {
  for (int k = first_; k < first_ + count_; ++k) {
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && lo[a] <= p_(a, k) && p_(a, k) <= hi[a];
    if (inside) visitor.visit(k, p_.col(k));
  }
}

// ---------------------------------------------------------------------------
// DenseTwin

namespace {

// b_ij of one entity as an n x n 0/1 matrix (row-major, local indices): from
// its bond list where it gives one, else from its rule.
std::vector<std::uint8_t> entity_bonds(const Entity& entity, int n, const ConstColumns& p0) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(n) * n, 0);
  BondList list;
  if (entity.list_bonds(p0, list)) {
    for (const BondList::Entry& e : list.entries()) {
      if (e.row < 0 || e.row >= n || e.col < 0 || e.col >= n) {
        throw std::invalid_argument("list_bonds gave the pair (" + std::to_string(e.row) + ", " +
                                    std::to_string(e.col) + "), outside the entity's " + std::to_string(n) +
                                    " particles");
      }
      b[static_cast<std::size_t>(e.row) * n + e.col] = 1;
    }
    return b;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) b[static_cast<std::size_t>(i) * n + j] = entity.bonded(i, j, p0) ? 1 : 0;
  }
  return b;
}

}  // namespace

DenseTwin::DenseTwin(DenseScene scene, Rows rows)
    : parts_(std::move(scene.entities)),
      time_step_(scene.time_step),
      rows_(rows),
      n_(static_cast<int>(scene.p.cols())),
      moving_(scene.moving),
      p_(std::move(scene.p)),
      v_(std::move(scene.v)),
      m_(std::move(scene.m)),
      p0_(std::move(scene.p0)),
      d_(std::move(scene.d)),
      steps_(scene.step),
      terrain_(p_, moving_, n_ - moving_),
      moving_queries_(p_, moving_, owners_, c_) {
  for (const DenseScene::Part& part : parts_) owners_.push_back({part.entity, part.block, part.name});
  if (v_.cols() != n_ || m_.cols() != n_ || p0_.cols() != n_ || d_.size() != n_ || moving_ < 0 || moving_ > n_) {
    throw std::invalid_argument("dense twin: p, v, m, p0 and d must all have N columns, and moving <= N");
  }
  const std::size_t n = static_cast<std::size_t>(n_);
  b_.assign(n * n, 0);
  c_.assign(n * n, 0);
  const bool collide_entities = scene.collide_entities;
  const WorldView view(p_.data(), v_.data(), m_.data(), p0_.data(), n_, moving_);
  // Rows of static particles stay zero (docs/model.md section 1: terrain is static).
  for (const DenseScene::Part& part : parts_) {
    const Block own = part.block;
    const ConstColumns p0_local = WorldView::local(view.p0, own);
    const std::vector<std::uint8_t> bonds = entity_bonds(*part.entity, own.count, p0_local);
    for (int li = 0; li < own.count; ++li) {
      const int i = own.global(li);
      const CollisionFilter filter = part.entity->collision_filter(li);
      for (int j = 0; j < n_; ++j) {
        std::uint8_t b = 0, c = 0;
        if (own.contains(j)) {
          // Bonds never cross entities; the entity's rules decide within it.
          const int lj = j - own.first;
          b = bonds[static_cast<std::size_t>(li) * own.count + lj];
          c = (i != j && part.entity->collides_own(li, lj, p0_local)) ? 1 : 0;
        } else if (j >= moving_) {
          c = filter.terrain ? 1 : 0;  // road(j): any terrain particle (section 4)
        } else {
          c = (filter.other_entities && collide_entities) ? 1 : 0;  // another entity
        }
        b_[static_cast<std::size_t>(i) * n + j] = b;
        c_[static_cast<std::size_t>(i) * n + j] = c;
      }
    }
  }
}

void DenseTwin::step() {
  const int moving = moving_;
  const int row_end = rows_ == Rows::All ? n_ : moving;
  const double t = time_step_;
  const std::size_t n = static_cast<std::size_t>(n_);
  const WorldView view(p_.data(), v_.data(), m_.data(), p0_.data(), n_, moving);

  // R from every entity's React over this twin's own start-of-step state,
  // with the brute-force terrain and moving queries; R of static particles is zero.
  Eigen::Matrix3Xd r = Eigen::Matrix3Xd::Zero(3, n_);
  for (const DenseScene::Part& part : parts_) {
    MutableColumns own_r(r.data() + 3 * static_cast<std::ptrdiff_t>(part.block.first), 3, part.block.count);
    own_r.setZero();
    part.entity->react(StepContext(view, part.block, &terrain_, steps_, t, &moving_queries_), own_r);
  }

  Eigen::Matrix3Xd p_next = p_, v_next = v_;
  for (int i = 0; i < row_end; ++i) {
    double bond[3] = {0.0, 0.0, 0.0}, contact[3] = {0.0, 0.0, 0.0};
    for (int j = 0; j < n_; ++j) {
      const std::uint8_t b = b_[static_cast<std::size_t>(i) * n + j];
      const std::uint8_t c = c_[static_cast<std::size_t>(i) * n + j];
      // A zero entry contributes 0 * (finite) = +-0, which leaves every sum
      // that starts at +0 unchanged, so skipping it is the same arithmetic
      // (and keeps 0 * inf = NaN out when 1 - |p0_j - p0_i|^2 / r2 overflows
      // for a pair that is not bonded).
      if (b == 0 && c == 0) continue;
      const double dx = p_(0, j) - p_(0, i), dy = p_(1, j) - p_(1, i), dz = p_(2, j) - p_(2, i);
      const double r2 = squared_norm(dx, dy, dz);
      if (r2 == 0.0) continue;  // coincident pair: contributes zero (section 1)
      if (b != 0) {
        const double ex = p0_(0, j) - p0_(0, i), ey = p0_(1, j) - p0_(1, i),
                     ez = p0_(2, j) - p0_(2, i);
        const double f = 1.0 - squared_norm(ex, ey, ez) / r2;
        bond[0] += b * dx * f;
        bond[1] += b * dy * f;
        bond[2] += b * dz * f;
      }
      if (c != 0) {
        const double f = std::min(0.0, 1.0 - 4.0 / r2);
        contact[0] += c * dx * f;
        contact[1] += c * dy * f;
        contact[2] += c * dz * f;
      }
    }
    for (int a = 0; a < 3; ++a) {
      const double v = ((d_[i] * v_(a, i) + bond[a]) + contact[a]) + r(a, i);
      v_next(a, i) = v;
      p_next(a, i) = p_(a, i) + t * v;
    }
  }

  // M from every entity's Remember, over the same start-of-step state; rows
  // the entity leaves alone keep m.
  Eigen::Matrix3Xd m_next = m_;
  for (const DenseScene::Part& part : parts_) {
    MutableColumns own_m(m_next.data() + 3 * static_cast<std::ptrdiff_t>(part.block.first), 3, part.block.count);
    part.entity->remember(StepContext(view, part.block, &terrain_, steps_, t, &moving_queries_), own_m);
  }

  // Same-size assignments: the storage (which terrain_ reads through p_) stays put.
  p_ = p_next;
  v_ = v_next;
  m_ = m_next;
  ++steps_;
}

void DenseTwin::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

double max_relative_deviation(const Eigen::Ref<const Eigen::Matrix3Xd>& p, const DenseTwin& dense) {
  if (p.cols() < dense.moving()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (int i = 0; i < dense.moving(); ++i) {
    const Eigen::Vector3d pd = dense.p().col(i);
    const Eigen::Vector3d diff = p.col(i) - pd;
    const double dev = std::sqrt(squared_norm(diff.x(), diff.y(), diff.z())) /
                       std::max(1.0, std::sqrt(squared_norm(pd.x(), pd.y(), pd.z())));
    // A NaN anywhere must fail the criterion, not vanish in a max.
    if (std::isnan(dev)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, dev);
  }
  return worst;
}

}  // namespace sixmat::testing
