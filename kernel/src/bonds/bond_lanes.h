// B for entities of one shape side by side in SIMD lanes. A crowd
// is made of copies of a few entities (replicate), and copies have the same
// b: the same rows with the same partners, shifted by their block. Up to
// kLanes consecutive copies form a group; lane r of a group's vector holds
// copy r, so every entry of every row is one vector load of the partners'
// coordinates (laid out lane by lane per local particle), with no gather and
// no shuffle, and each lane sums its own row in ascending j.
//
// Each entry's term is computed in its row as the formula reads,
// (p_j - p_i)(1 - L0^2 / |p_j - p_i|^2), zero for a coincident pair: the
// bits of the pair path (bonds.h), whose mirrored entries take -term(j, i),
// which is exactly term(i, j). It costs a division per entry rather than per
// pair, but runs kLanes rows per instruction: crowd_100's B took 0.28 of the
// pair path's time with 8 lanes, crowd_1000's 0.39.
//
// An entity alike no neighbour puts its own rows side by side instead: lane
// r of a row strip holds row first_row + r, and each partner of any of the
// strip's rows is one broadcast, which the lanes not bonded to it skip (they
// add +0, which leaves a sum that started at +0 unchanged: the same bits).
// That pays where the rows of a strip share most partners, as in the
// Roller's nearly full b; an entity whose strips would leave most lanes idle
// keeps the pair path.
#pragma once

#include <cstdint>
#include <vector>

#include "core/blocks.h"
#include "core/simd.h"

namespace sixmat {

struct BondLanes {
  static constexpr int kLanes = 8;

  struct Group {
    int first_entity;          // its entities are [first_entity, first_entity + lanes)
    int lanes;                 // 2 .. kLanes
    int rows;                  // rows of each entity
    std::uint32_t row_offset;  // into local_start: the group's rows + 1 offsets
  };
  std::vector<Group> groups;
  std::vector<int> group_of;               // (entities) group holding the entity, or -1
  std::vector<std::uint32_t> local_start;  // per group, rows + 1 offsets into local_col
  std::vector<std::uint32_t> local_col;    // partner j - block.first, ascending within a row
  std::vector<double> rest;                // kLanes per local entry: lane r's L0^2

  struct RowStrip {
    int first_row;                // global row of lane 0
    int rows;                     // 1 .. kLanes
    std::uint32_t col_begin;      // into strip_col: the strip's partners are [col_begin, col_end)
    std::uint32_t col_end;
  };
  std::vector<RowStrip> row_strips;
  std::vector<std::uint32_t> entity_strips;  // (entities + 1) offsets into row_strips; none: the pair path
  std::vector<std::uint32_t> strip_col;      // partner j - block.first, ascending: every row's of the block
  std::vector<double> strip_rest;            // kLanes per strip_col: lane r's L0^2, or -1 where not bonded

  /// A row strip costs one vector step per partner; it is used where the
  /// entity's entries fill at least this many of kLanes lanes on average.
  static constexpr int kMinBusyLanes = 2;

  /// Groups runs of consecutive entities with the same rows of b (row_start,
  /// col, rest_sq as BondRows holds them). An entity alike no neighbour
  /// stays out (group_of = -1): one lane in kLanes would not pay; its rows
  /// go into row strips where they fill enough lanes.
  void build(const BlockLayout& layout, const std::vector<std::uint32_t>& row_start,
             const std::vector<std::uint32_t>& col, const std::vector<double>& rest_sq);
  void clear();
  std::size_t bytes() const;
  bool has_row_strips(int e) const {
    return !entity_strips.empty() && entity_strips[e] != entity_strips[e + 1];
  }
  /// Every entity in a group or in row strips: the pair path is not needed.
  bool covers_every_entity() const;
};

/// B (bond.col(i) for each row i, bond laid out as State::bond) of the rows of
/// group g's entities within [e0, e1), from positions p (as State::p), in
/// the lanes of `simd` (every variant gives the same bits). The group's
/// other entities are read, not written.
void compute_lane_group(const BondLanes& lanes, const BlockLayout& layout, int g, int e0, int e1,
                        const double* p, double* bond, Simd simd);

/// B of the rows of entity e (which has row strips), as compute_lane_group.
void compute_row_strips(const BondLanes& lanes, const BlockLayout& layout, int e, const double* p, double* bond,
                        Simd simd);

}  // namespace sixmat
