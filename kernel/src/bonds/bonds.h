// b as sparse rows: CSR over moving particles, columns ascending, with the
// rest length squared |p0_j - p0_i|^2 stored per entry (docs/model.md section 1).
#pragma once

#include <cstdint>
#include <vector>

#include "core/blocks.h"
#include "bonds/bond_lanes.h"
#include "core/state.h"

namespace sixmat {

struct BondRows {
  std::vector<std::uint32_t> row_start;  // (moving + 1) offsets into col / rest_sq
  std::vector<std::uint32_t> col;        // global j, ascending within a row
  std::vector<double> rest_sq;           // |p0_j - p0_i|^2 per entry

  // Each bonded pair is evaluated once: the term of entry (j, i) is exactly
  // the negation of that of (i, j) (p_i - p_j = -(p_j - p_i) in IEEE
  // arithmetic, and both squares and rest lengths agree). Pairs belong to the
  // row of their lower particle (or to their row when b is not symmetric) and
  // are listed row by row in ascending j; rows whose pairs have consecutive j
  // are evaluated with contiguous loads, which the compiler vectorises.
  std::vector<std::uint32_t> row_pairs;      // (moving + 1) offsets into the pair arrays
  std::vector<std::uint8_t> row_contiguous;  // (moving) 1 when a row's pairs have j, j+1, ...
  std::vector<std::uint32_t> pair_j;         // (pairs) the other particle
  std::vector<double> pair_rest_sq;          // (pairs) rest length squared
  std::vector<std::uint32_t> entry_pair;     // (entries) pair whose term the entry takes
  std::vector<double> entry_sign;            // (entries) +1 or -1: the entry takes sign * term
  std::vector<std::uint8_t> row_simple;      // (moving) 1: mirrors first, then own pairs in order

  // Copies of one shape, or an entity's own rows, in SIMD lanes
  // (bond_lanes.h), for the fused step.
  BondLanes lanes;

  // Scratch of the pair path (the three functions at the end): positions as
  // separate coordinate arrays (moving) and each pair's term (pairs). Empty
  // after a build that put every entity in a lane group, until
  // size_world_scratch().
  mutable std::vector<double> px, py, pz, tx, ty, tz;

  // (entities) 1 where the rows came from the entity's list (Entity::list_bonds),
  // 0 where from asking bonded(i, j) for every pair.
  std::vector<std::uint8_t> listed;

  /// Builds rows from each entity's bond list, or its bond rule where it lists
  /// none, over its placed p0: the same rows either way. Bonds never cross
  /// entities (docs/model.md section 4).
  void build(const State& state, const BlockLayout& layout);
  /// Derives the pair lists from the rows (after build, or after editing rows
  /// in tests), and drops the lane groups, which build makes from the layout.
  void build_pairs();
  std::size_t entries() const { return col.size(); }
  std::size_t pairs() const { return pair_j.size(); }
  std::size_t bytes() const;
  /// Sizes the pair path's scratch for every row (before that path's jobs start).
  void size_world_scratch() const;
};

/// The pair path (with its scratch sized: see px above):
/// copies the moving positions into px, py, pz (once per step, before the terms).
void gather_bond_positions(const BondRows& bonds, const State& state, int begin, int end);

/// The term (p_j - p_i)(1 - L0^2/|p_j - p_i|^2) of the pairs of rows [begin, end)
/// into tx, ty, tz (zero for a coincident pair), contiguous rows in the lanes of `simd`.
void compute_bond_terms(const BondRows& bonds, int begin, int end, Simd simd);

/// B for the rows of entities [e0, e1): entities in lane groups or row
/// strips through them, the others by the pair path (the three functions
/// above), with the same bits for every `simd`.
void compute_entity_bonds(const BondRows& bonds, const State& state, const BlockLayout& layout, int e0, int e1,
                          Eigen::Matrix3Xd& bond, Simd simd);

/// B for moving rows [begin, end) from the pair terms: bond.col(i) = sum_j b_ij (p_j - p_i)(1 - L0^2 / |p_j - p_i|^2),
/// summed in ascending j; a coincident pair contributes zero.
void compute_bond_forces(const BondRows& bonds, const State& state, int begin, int end,
                         Eigen::Matrix3Xd& bond);

}  // namespace sixmat
