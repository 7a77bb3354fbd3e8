#include "contacts.h"

#include <algorithm>
#include <cmath>

namespace sixmat {

namespace {

constexpr double kRange = 2.0;  // contact range: unit balls overlap below distance 2

double sq_dist(const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return dx * dx + dy * dy + dz * dz;
}

// Cell key of a point for the moving-particle hash grid: 21 bits per axis,
// far-away points clamped into the outermost cells (still correct, only slower).
std::uint64_t cell_key(const double* x, double inv_h, std::int64_t offset[3]) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    double f = std::floor(x[a] * inv_h);
    if (std::isnan(f)) f = 0.0;
    const std::int64_t c = static_cast<std::int64_t>(std::clamp(f, -1048576.0, 1048575.0)) + 1048576;
    offset[a] = c;
    key = (key << 21) | static_cast<std::uint64_t>(c);
  }
  return key;
}

// Open-addressing table from cell key to a range of the particles sorted by key.
struct CellTable {
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> begin, end;
  std::uint64_t mask = 0;
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  void reset(std::size_t cells) {
    std::size_t cap = 16;
    while (cap < 2 * cells) cap <<= 1;
    keys.assign(cap, kEmpty);
    begin.assign(cap, 0);
    end.assign(cap, 0);
    mask = cap - 1;
  }
  static std::uint64_t mix(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return k;
  }
  std::size_t slot(std::uint64_t key) const {
    std::size_t s = mix(key) & mask;
    while (keys[s] != kEmpty && keys[s] != key) s = (s + 1) & mask;
    return s;
  }
};

}  // namespace

void ContactCandidates::init(const State& state, double skin) {
  skin_ = skin;
  first_ = true;
  terrain_ref_.setZero(3, state.moving);
  moving_ref_.setZero(3, state.moving);
  terrain_rows_.assign(state.moving, {});
  moving_rows_.assign(state.moving, {});
  stale_.assign(state.moving, 1);
  terrain_rebuilds_ = moving_rebuilds_ = 0;
}

void ContactCandidates::update(const State& state, const CollisionRules& rules,
                               const TerrainGrid& grid, ThreadPool& pool) {
  const int n = state.moving;
  const double* p = state.p.data();
  const double radius = kRange + skin_;
  const double terrain_limit = (0.9 * skin_) * (0.9 * skin_);
  // Terrain rows: each particle on its own, since terrain does not move.
  pool.parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      if (!rules.with_terrain(i) || grid.count() == 0) continue;
      if (!first_ && !(sq_dist(p + 3 * i, terrain_ref_.col(i).data()) > terrain_limit)) continue;
      const Eigen::Vector3d x = state.p.col(i);
      terrain_ref_.col(i) = x;
      terrain_rows_[i].clear();
      grid.gather_within(x, radius, terrain_rows_[i]);
      stale_[i] = 1;
    }
  }, 256);
  bool rebuilt = false;
  for (int i = 0; i < n; ++i) {
    terrain_rebuilds_ += stale_[i];
    rebuilt = rebuilt || stale_[i];
    stale_[i] = 0;
  }
  if (!rules.any_may_hit_moving()) {
    first_ = false;
    if (rebuilt) count_entries();
    return;
  }
  bool rebuild = first_;
  const double moving_limit = (0.45 * skin_) * (0.45 * skin_);
  for (int i = 0; i < n && !rebuild; ++i) {
    // A NaN displacement also rebuilds: the comparison is written to be true then.
    rebuild = !(sq_dist(p + 3 * i, moving_ref_.col(i).data()) <= moving_limit);
  }
  first_ = false;
  if (rebuild) rebuild_moving(state, rules, pool);
  if (rebuilt || rebuild) count_entries();
}

void ContactCandidates::rebuild_moving(const State& state, const CollisionRules& rules,
                                       ThreadPool& pool) {
  ++moving_rebuilds_;
  const int n = state.moving;
  const double* p = state.p.data();
  moving_ref_ = state.p.leftCols(n);
  const double radius = kRange + skin_;
  const double r2 = radius * radius;
  const double inv_h = 1.0 / radius;
  // Bin every moving particle (any may be a j), sorted by (cell, index).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);
  std::vector<std::int64_t> cell(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    order[i] = {cell_key(p + 3 * i, inv_h, &cell[3 * static_cast<std::size_t>(i)]),
                static_cast<std::uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());
  CellTable table;
  std::size_t distinct = 0;
  for (int k = 0; k < n; ++k) distinct += (k == 0 || order[k].first != order[k - 1].first);
  table.reset(distinct);
  for (int k = 0; k < n; ++k) {
    const std::size_t s = table.slot(order[k].first);
    if (table.keys[s] == CellTable::kEmpty) {
      table.keys[s] = order[k].first;
      table.begin[s] = static_cast<std::uint32_t>(k);
    }
    table.end[s] = static_cast<std::uint32_t>(k + 1);
  }
  pool.parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      std::vector<std::uint32_t>& row = moving_rows_[i];
      row.clear();
      if (!rules.may_hit_moving(i)) continue;
      const std::int64_t* c = &cell[3 * static_cast<std::size_t>(i)];
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const std::int64_t cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
            if (cx < 0 || cy < 0 || cz < 0 || cx >= (1 << 21) || cy >= (1 << 21) ||
                cz >= (1 << 21)) {
              continue;
            }
            const std::uint64_t key = (static_cast<std::uint64_t>(cx) << 42) |
                                      (static_cast<std::uint64_t>(cy) << 21) |
                                      static_cast<std::uint64_t>(cz);
            const std::size_t s = table.slot(key);
            if (table.keys[s] != key) continue;
            for (std::uint32_t k = table.begin[s]; k < table.end[s]; ++k) {
              const std::uint32_t j = order[k].second;
              if (j == static_cast<std::uint32_t>(i)) continue;
              if (!(sq_dist(p + 3 * i, p + 3 * static_cast<std::size_t>(j)) < r2)) continue;
              if (rules.moving_pair(state, i, static_cast<int>(j))) row.push_back(j);
            }
          }
        }
      }
      std::sort(row.begin(), row.end());
    }
  }, 256);
}

void ContactCandidates::count_entries() {
  entries_ = 0;
  for (const auto& r : terrain_rows_) entries_ += r.size();
  for (const auto& r : moving_rows_) entries_ += r.size();
}

std::size_t ContactCandidates::bytes() const {
  std::size_t b = static_cast<std::size_t>(terrain_ref_.size() + moving_ref_.size()) * sizeof(double);
  for (const auto& r : terrain_rows_) b += r.capacity() * sizeof(std::uint32_t) + sizeof(r);
  for (const auto& r : moving_rows_) b += r.capacity() * sizeof(std::uint32_t) + sizeof(r);
  return b;
}

namespace {
inline void add_contacts(const std::vector<std::uint32_t>& row, const double* p, double xi,
                         double yi, double zi, double& cx, double& cy, double& cz) {
  for (const std::uint32_t j : row) {
    const double* q = p + 3 * static_cast<std::size_t>(j);
    const double dx = q[0] - xi, dy = q[1] - yi, dz = q[2] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz;
    // min(0, 1 - 4/r2) is zero from r2 >= 4 on; a coincident pair contributes zero.
    if (!(r2 < 4.0) || r2 == 0.0) continue;
    const double f = 1.0 - 4.0 / r2;
    cx += dx * f;
    cy += dy * f;
    cz += dz * f;
  }
}
}  // namespace

void compute_contact_forces(const ContactCandidates& contacts, const State& state, int begin,
                            int end, Eigen::Matrix3Xd& contact) {
  const double* p = state.p.data();
  for (int i = begin; i < end; ++i) {
    const double xi = p[3 * i], yi = p[3 * i + 1], zi = p[3 * i + 2];
    double cx = 0.0, cy = 0.0, cz = 0.0;
    add_contacts(contacts.moving_row(i), p, xi, yi, zi, cx, cy, cz);
    add_contacts(contacts.terrain_row(i), p, xi, yi, zi, cx, cy, cz);
    contact(0, i) = cx;
    contact(1, i) = cy;
    contact(2, i) = cz;
  }
}

}  // namespace sixmat
