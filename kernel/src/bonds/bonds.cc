#include "bonds/bonds.h"

#include <algorithm>
#include <stdexcept>

#include "bonds/listed_bonds.h"

namespace sixmat {

void BondRows::build(const State& state, const BlockLayout& layout) {
  row_start.assign(1, 0);
  col.clear();
  rest_sq.clear();
  row_start.reserve(static_cast<std::size_t>(layout.moving) + 1);
  const WorldView world = state.view();
  listed.assign(layout.entities.size(), 0);
  for (std::size_t e = 0; e < layout.entities.size(); ++e) {
    const EntitySlot& slot = layout.entities[e];
    const Block b = slot.block;
    const ConstColumns p0 = WorldView::local(world.p0, b);
    // One entry in ascending j, as the formula's row reads.
    auto add = [&](int i, int j) {
      const double dx = p0(0, j) - p0(0, i);
      const double dy = p0(1, j) - p0(1, i);
      const double dz = p0(2, j) - p0(2, i);
      col.push_back(static_cast<std::uint32_t>(b.global(j)));
      rest_sq.push_back(dx * dx + dy * dy + dz * dz);
    };
    BondList list;
    if (slot.entity->list_bonds(p0, list)) {
      listed[e] = 1;
      const LocalRows rows = sort_listed_bonds(list.entries(), b.count,
                                               "entity '" + slot.name + "' (plugin " + slot.plugin + ")");
      list = BondList();  // its memory back before the rows grow
      for (int i = 0; i < b.count; ++i) {
        for (std::uint32_t k = rows.row_start[i]; k < rows.row_start[i + 1]; ++k) add(i, static_cast<int>(rows.col[k]));
        if (col.size() > UINT32_MAX) throw std::length_error("too many bonds for 32-bit offsets");
        row_start.push_back(static_cast<std::uint32_t>(col.size()));
      }
      continue;
    }
    for (int i = 0; i < b.count; ++i) {
      for (int j = 0; j < b.count; ++j) {
        if (slot.entity->bonded(i, j, p0)) add(i, j);
      }
      if (col.size() > UINT32_MAX) throw std::length_error("too many bonds for 32-bit offsets");
      row_start.push_back(static_cast<std::uint32_t>(col.size()));
    }
  }
  build_pairs();
  lanes.build(layout, row_start, col, rest_sq);
  // The fused step takes only entities in neither lane groups nor row
  // strips by the pair path; with none, its scratch waits for a step that
  // cuts rows evenly.
  if (lanes.covers_every_entity()) {
    for (auto* v : {&px, &py, &pz, &tx, &ty, &tz}) {
      v->clear();
      v->shrink_to_fit();
    }
  }
}

void BondRows::size_world_scratch() const {
  if (px.size() == row_contiguous.size() && tx.size() == pair_j.size()) return;
  for (auto* v : {&px, &py, &pz}) v->assign(row_contiguous.size(), 0.0);
  for (auto* v : {&tx, &ty, &tz}) v->assign(pair_j.size(), 0.0);
}

void BondRows::build_pairs() {
  const std::uint32_t rows = static_cast<std::uint32_t>(row_start.size() - 1);
  lanes.clear();
  row_pairs.assign(1, 0);
  row_contiguous.assign(rows, 1);
  pair_j.clear();
  pair_rest_sq.clear();
  entry_pair.assign(col.size(), 0);
  entry_sign.assign(col.size(), 1.0);
  auto find = [&](std::uint32_t row, std::uint32_t j) -> std::int64_t {
    const auto first = col.begin() + row_start[row], last = col.begin() + row_start[row + 1];
    const auto it = std::lower_bound(first, last, j);
    return it != last && *it == j ? it - col.begin() : -1;
  };
  for (std::uint32_t i = 0; i < rows; ++i) {
    for (std::uint32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
      const std::uint32_t j = col[e];
      const std::int64_t mirror = (j < rows && j != i) ? find(j, i) : -1;
      // A symmetric pair is evaluated from its lower row; the higher row's
      // entry then takes it with the sign flipped (below, when it is reached).
      if (mirror >= 0 && j < i) continue;
      const std::uint32_t k = static_cast<std::uint32_t>(pair_j.size());
      if (k > row_pairs.back() && pair_j.back() + 1 != j) row_contiguous[i] = 0;
      pair_j.push_back(j);
      pair_rest_sq.push_back(rest_sq[e]);
      entry_pair[e] = k;
      if (mirror >= 0) {
        entry_pair[mirror] = k;
        entry_sign[mirror] = -1.0;
      }
    }
    row_pairs.push_back(static_cast<std::uint32_t>(pair_j.size()));
  }
  // A row is simple when its entries are the mirrors (sign -1) followed by its
  // own pairs in order, the shape of every symmetric b.
  row_simple.assign(rows, 1);
  for (std::uint32_t i = 0; i < rows; ++i) {
    const std::uint32_t own = row_pairs[i + 1] - row_pairs[i];
    const std::uint32_t split = row_start[i + 1] - own;
    for (std::uint32_t e = row_start[i]; e < row_start[i + 1]; ++e) {
      const bool ok = e < split ? entry_sign[e] < 0.0 : entry_pair[e] == row_pairs[i] + (e - split);
      if (!ok) row_simple[i] = 0;
    }
  }
  // Without lane groups every row takes the pair path.
  size_world_scratch();
}

std::size_t BondRows::bytes() const {
  std::size_t b = (row_start.capacity() + col.capacity() + row_pairs.capacity() + pair_j.capacity() +
                   entry_pair.capacity()) * sizeof(std::uint32_t) +
                  (rest_sq.capacity() + pair_rest_sq.capacity() + entry_sign.capacity()) * sizeof(double) +
                  row_contiguous.capacity() + row_simple.capacity();
  for (const auto* v : {&px, &py, &pz, &tx, &ty, &tz}) b += v->capacity() * sizeof(double);
  return b + lanes.bytes();
}

void gather_bond_positions(const BondRows& bonds, const State& state, int begin, int end) {
  const double* p = state.p.data();
  for (int i = begin; i < end; ++i) {
    bonds.px[i] = p[3 * i];
    bonds.py[i] = p[3 * i + 1];
    bonds.pz[i] = p[3 * i + 2];
  }
}

namespace {

// One pair's term, written as the formula reads; r2 == 0 (coincident) gives 0.
inline void pair_term(double dx, double dy, double dz, double rest, double& tx, double& ty,
                      double& tz) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double f = r2 == 0.0 ? 0.0 : 1.0 - rest / r2;
  tx = dx * f;
  ty = dy * f;
  tz = dz * f;
}

// Pairs k0..k1 of a row at (xi, yi, zi) whose partners are j0, j0 + 1, ...:
// contiguous loads, so the loop vectorises (in each variant's lanes).
struct ContiguousRow {
  const double *px, *py, *pz, *rest;
  double xi, yi, zi;
  std::uint32_t n;
  double *tx, *ty, *tz;
};

__attribute__((always_inline)) inline void contiguous_terms(const ContiguousRow& row) {
  const double* __restrict px = row.px;
  const double* __restrict py = row.py;
  const double* __restrict pz = row.pz;
  const double* __restrict rest = row.rest;
  double* __restrict tx = row.tx;
  double* __restrict ty = row.ty;
  double* __restrict tz = row.tz;
  const double xi = row.xi, yi = row.yi, zi = row.zi;
  for (std::uint32_t k = 0; k < row.n; ++k) {
    const double dx = px[k] - xi, dy = py[k] - yi, dz = pz[k] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz;
    // Divided unconditionally so the loop if-converts; the select discards
    // the 0/0 of a coincident pair.
    const double q = rest[k] / r2;
    const double f = r2 == 0.0 ? 0.0 : 1.0 - q;
    tx[k] = dx * f;
    ty[k] = dy * f;
    tz[k] = dz * f;
  }
}

void contiguous_baseline(const ContiguousRow& row) { contiguous_terms(row); }
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2"))) void contiguous_avx2(const ContiguousRow& row) { contiguous_terms(row); }
__attribute__((target("avx512f"))) void contiguous_avx512(const ContiguousRow& row) { contiguous_terms(row); }
#endif

void contiguous_terms_in(Simd simd, const ContiguousRow& row) {
  switch (simd) {
#if defined(__GNUC__) && defined(__x86_64__)
    case Simd::Avx512:
      contiguous_avx512(row);
      return;
    case Simd::Avx2:
      contiguous_avx2(row);
      return;
#endif
    default:
      contiguous_baseline(row);
  }
}

}  // namespace

void compute_bond_terms(const BondRows& bonds, int begin, int end, Simd simd) {
  const double *px = bonds.px.data(), *py = bonds.py.data(), *pz = bonds.pz.data();
  for (int i = begin; i < end; ++i) {
    const std::uint32_t k0 = bonds.row_pairs[i], k1 = bonds.row_pairs[i + 1];
    if (k0 == k1) continue;
    const double xi = px[i], yi = py[i], zi = pz[i];
    if (bonds.row_contiguous[i]) {
      const std::uint32_t j0 = bonds.pair_j[k0];
      contiguous_terms_in(simd, {px + j0, py + j0, pz + j0, bonds.pair_rest_sq.data() + k0, xi, yi, zi, k1 - k0,
                                 bonds.tx.data() + k0, bonds.ty.data() + k0, bonds.tz.data() + k0});
      continue;
    }
    for (std::uint32_t k = k0; k < k1; ++k) {
      const std::uint32_t j = bonds.pair_j[k];
      pair_term(px[j] - xi, py[j] - yi, pz[j] - zi, bonds.pair_rest_sq[k], bonds.tx[k], bonds.ty[k],
                bonds.tz[k]);
    }
  }
}

void compute_bond_forces(const BondRows& bonds, const State&, int begin, int end,
                         Eigen::Matrix3Xd& bond) {
  const double *tx = bonds.tx.data(), *ty = bonds.ty.data(), *tz = bonds.tz.data();
  const std::uint32_t* pair = bonds.entry_pair.data();
  const double* sign = bonds.entry_sign.data();
  for (int i = begin; i < end; ++i) {
    // Ascending j, as the row of the formula; sign * term is exact (sign is +-1).
    double bx = 0.0, by = 0.0, bz = 0.0;
    if (bonds.row_simple[i]) {
      // Mirrored entries (j < i) first, then the row's own pairs in order:
      // the same sums without the sign products (b - t == b + (-1) t exactly).
      const std::uint32_t split = bonds.row_start[i + 1] - (bonds.row_pairs[i + 1] - bonds.row_pairs[i]);
      for (std::uint32_t e = bonds.row_start[i]; e < split; ++e) {
        const std::uint32_t k = pair[e];
        bx -= tx[k];
        by -= ty[k];
        bz -= tz[k];
      }
      for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
        bx += tx[k];
        by += ty[k];
        bz += tz[k];
      }
      bond(0, i) = bx;
      bond(1, i) = by;
      bond(2, i) = bz;
      continue;
    }
    for (std::uint32_t e = bonds.row_start[i]; e < bonds.row_start[i + 1]; ++e) {
      const std::uint32_t k = pair[e];
      const double s = sign[e];
      bx += s * tx[k];
      by += s * ty[k];
      bz += s * tz[k];
    }
    bond(0, i) = bx;
    bond(1, i) = by;
    bond(2, i) = bz;
  }
}

void compute_entity_bonds(const BondRows& bonds, const State& state, const BlockLayout& layout, int e0, int e1,
                          Eigen::Matrix3Xd& bond, Simd simd) {
  const std::vector<int>& group_of = bonds.lanes.group_of;
  for (int e = e0; e < e1;) {
    const int g = group_of.empty() ? -1 : group_of[e];
    if (g >= 0) {
      compute_lane_group(bonds.lanes, layout, g, e, e1, state.p.data(), bond.data(), simd);
      const BondLanes::Group& group = bonds.lanes.groups[g];
      e = std::min(e1, group.first_entity + group.lanes);
      continue;
    }
    if (bonds.lanes.has_row_strips(e)) {
      compute_row_strips(bonds.lanes, layout, e, state.p.data(), bond.data(), simd);
      ++e;
      continue;
    }
    // A run of entities in neither: their rows by the pair path.
    auto pair_path = [&](int f) { return group_of.empty() || (group_of[f] < 0 && !bonds.lanes.has_row_strips(f)); };
    int end = e + 1;
    while (end < e1 && pair_path(end)) ++end;
    const int r0 = layout.entities[e].block.first;
    const Block last = layout.entities[end - 1].block;
    const int r1 = last.first + last.count;
    gather_bond_positions(bonds, state, r0, r1);
    compute_bond_terms(bonds, r0, r1, simd);
    compute_bond_forces(bonds, state, r0, r1, bond);
    e = end;
  }
}

}  // namespace sixmat
