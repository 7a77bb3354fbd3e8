// b as sparse rows: CSR over moving particles, columns ascending, with the
// rest length squared |p0_j - p0_i|^2 stored per entry (model.md section 1).
#pragma once

#include <cstdint>
#include <vector>

#include "blocks.h"
#include "state.h"

namespace sixmat {

struct BondRows {
  std::vector<std::uint32_t> row_start;  // (moving + 1) offsets into col / rest_sq
  std::vector<std::uint32_t> col;        // global j, ascending within a row
  std::vector<double> rest_sq;           // |p0_j - p0_i|^2 per entry

  /// Builds rows from each entity's bond rule over its placed p0. Bonds never
  /// cross entities (model.md section 4).
  void build(const State& state, const BlockLayout& layout);
  std::size_t entries() const { return col.size(); }
  std::size_t bytes() const;
};

/// B for moving rows [begin, end): bond.col(i) = sum_j b_ij (p_j - p_i)(1 - L0^2 / |p_j - p_i|^2),
/// summed in ascending j; a coincident pair contributes zero.
void compute_bond_forces(const BondRows& bonds, const State& state, int begin, int end,
                         Eigen::Matrix3Xd& bond);

}  // namespace sixmat
