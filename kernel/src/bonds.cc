#include "bonds.h"

#include <stdexcept>

namespace sixmat {

void BondRows::build(const State& state, const BlockLayout& layout) {
  row_start.assign(1, 0);
  col.clear();
  rest_sq.clear();
  row_start.reserve(static_cast<std::size_t>(layout.moving) + 1);
  const WorldView world = state.view();
  for (const EntitySlot& slot : layout.entities) {
    const Block b = slot.block;
    const ConstColumns p0 = WorldView::local(world.p0, b);
    for (int i = 0; i < b.count; ++i) {
      for (int j = 0; j < b.count; ++j) {
        if (!slot.entity->bonded(i, j, p0)) continue;
        const double dx = p0(0, j) - p0(0, i);
        const double dy = p0(1, j) - p0(1, i);
        const double dz = p0(2, j) - p0(2, i);
        col.push_back(static_cast<std::uint32_t>(b.global(j)));
        rest_sq.push_back(dx * dx + dy * dy + dz * dz);
      }
      if (col.size() > UINT32_MAX) throw std::length_error("too many bonds for 32-bit offsets");
      row_start.push_back(static_cast<std::uint32_t>(col.size()));
    }
  }
}

std::size_t BondRows::bytes() const {
  return row_start.capacity() * sizeof(std::uint32_t) + col.capacity() * sizeof(std::uint32_t) +
         rest_sq.capacity() * sizeof(double);
}

void compute_bond_forces(const BondRows& bonds, const State& state, int begin, int end,
                         Eigen::Matrix3Xd& bond) {
  const double* p = state.p.data();
  const std::uint32_t* col = bonds.col.data();
  const double* rest = bonds.rest_sq.data();
  for (int i = begin; i < end; ++i) {
    const double xi = p[3 * i], yi = p[3 * i + 1], zi = p[3 * i + 2];
    double bx = 0.0, by = 0.0, bz = 0.0;
    for (std::uint32_t e = bonds.row_start[i]; e < bonds.row_start[i + 1]; ++e) {
      const std::size_t j = col[e];
      const double dx = p[3 * j] - xi, dy = p[3 * j + 1] - yi, dz = p[3 * j + 2] - zi;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 == 0.0) continue;  // coincident: the formula's 0/0 is read as zero
      const double f = 1.0 - rest[e] / r2;
      bx += dx * f;
      by += dy * f;
      bz += dz * f;
    }
    bond(0, i) = bx;
    bond(1, i) = by;
    bond(2, i) = bz;
  }
}

}  // namespace sixmat
