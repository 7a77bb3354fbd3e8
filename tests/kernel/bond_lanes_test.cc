// B in SIMD lanes (bond_lanes.h): which entities are grouped as copies or
// put their rows into row strips, and that every kernel gives the bits of
// the pair path and of the literal sum of docs/model.md section 1, for any cut of
// the entities (the fused step's pieces may start or end inside a group).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "bonds/bonds.h"
#include "dense_reference.h"
#include "scenes.h"
#include "integrators/step.h"

namespace sixmat::testing {
namespace {

// b_ij = bonded(i, j) over n particles in a loose cluster drawn from seed
// (row i = what acts on i).
template <class Rule>
std::shared_ptr<MatrixEntity> matrix_entity(int n, unsigned seed, Rule bonded) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::Matrix3Xd p0(3, n);
  for (int i = 0; i < n; ++i) p0.col(i) = Eigen::Vector3d(u(rng), u(rng) + 6.0, u(rng));
  std::vector<std::vector<char>> b(n, std::vector<char>(n, 0)), c(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) b[i][j] = bonded(i, j);
  }
  return std::make_shared<MatrixEntity>(p0, b, c, Eigen::Matrix3Xd::Zero(3, n), Eigen::VectorXd::Constant(n, 0.9),
                                        false, false);
}

// An asymmetric b, one of a few patterns, with most pairs bonded.
std::shared_ptr<MatrixEntity> lopsided(int n, int pattern, unsigned seed) {
  return matrix_entity(n, seed, [&](int i, int j) { return i != j && (i * 7 + j * 3 + pattern) % 4 != 0; });
}

// One partner per row, scattered: a row strip would keep one lane in eight busy.
std::shared_ptr<MatrixEntity> scattered(int n, unsigned seed) {
  return matrix_entity(n, seed, [&](int i, int j) { return j == (5 * i + 3) % n && j != i; });
}

// Entities, in layout order:
//   0-2 chains of 40 (a group of 3)         3 a chain of 30 (alone)
//   4-13 chains of 40 (groups of 8 and 2)   14 lopsided, pattern 1 (alone)
//   15-16 lopsided, pattern 2, different clusters (a group of 2: the same b,
//         other rest lengths)              17 a chain of 40 with a longer reach (alone)
//   18 scattered, 24 particles (alone, and left to the pair path)
// with the positions stirred, and one bonded pair each of entities 5 and 3
// (in a group and in row strips) made coincident.
std::unique_ptr<World> mixed_world() {
  WorldBuilder builder;
  int e = 0;
  auto chain = [&](int n, double reach) {
    Placement placement;
    placement.position = Eigen::Vector3d(7.0 * e, 4.0, 0.0);
    builder.add_entity("chain" + std::to_string(e++), "test",
                       std::make_shared<ChainEntity>(n, 0.3, reach, Eigen::Vector3d::Zero()), placement);
  };
  auto matrix = [&](std::shared_ptr<MatrixEntity> entity) {
    Placement placement;
    placement.position = Eigen::Vector3d(7.0 * e, 0.0, 0.0);
    builder.add_entity("matrix" + std::to_string(e++), "test", std::move(entity), placement);
  };
  for (int k = 0; k < 3; ++k) chain(40, 2.5);
  chain(30, 2.5);
  for (int k = 0; k < 10; ++k) chain(40, 2.5);
  matrix(lopsided(12, 1, 1));
  matrix(lopsided(12, 2, 2));
  matrix(lopsided(12, 2, 3));
  chain(40, 3.1);
  matrix(scattered(24, 4));
  auto world = builder.build(WorldSettings{});
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0.0, 0.05);
  State& st = world->state;
  for (int i = 0; i < st.moving; ++i) {
    for (int a = 0; a < 3; ++a) st.p(a, i) += jitter(rng);
  }
  for (const int e : {5, 3}) {
    const int i = world->layout.entities[e].block.first + 10;
    st.p.col(i + 1) = st.p.col(i);  // bonded (0.3 apart at rest), now coincident
  }
  return world;
}

Eigen::Matrix3Xd pair_path(const World& world) {
  const State& st = world.state;
  Eigen::Matrix3Xd bond = Eigen::Matrix3Xd::Constant(3, st.moving, -7.0);
  world.bonds.size_world_scratch();
  gather_bond_positions(world.bonds, st, 0, st.moving);
  compute_bond_terms(world.bonds, 0, st.moving, Simd::Baseline);
  compute_bond_forces(world.bonds, st, 0, st.moving, bond);
  return bond;
}

bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

std::vector<Simd> kernels_here() {
  std::vector<Simd> k;
  for (const Simd kernel : kSimdVariants) {
    if (simd_runs_here(kernel)) k.push_back(kernel);
  }
  return k;
}

TEST(BondLanes, GroupsRunsOfAlikeEntitiesUpToEightLanes) {
  const auto world = mixed_world();
  const BondLanes& lanes = world->bonds.lanes;
  const std::vector<int> expected_group = {0, 0, 0, -1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, -1, 3, 3, -1, -1};
  EXPECT_EQ(lanes.group_of, expected_group);
  ASSERT_EQ(lanes.groups.size(), 4u);
  EXPECT_EQ(lanes.groups[0].lanes, 3);
  EXPECT_EQ(lanes.groups[1].lanes, 8);
  EXPECT_EQ(lanes.groups[2].first_entity, 12);
  EXPECT_EQ(lanes.groups[2].lanes, 2);
  EXPECT_EQ(lanes.groups[3].rows, 12);
  // The entities alone: row strips where their rows share partners.
  for (const int e : {3, 14, 17}) EXPECT_TRUE(lanes.has_row_strips(e)) << "entity " << e;
  for (const int e : {0, 4, 15, 18}) EXPECT_FALSE(lanes.has_row_strips(e)) << "entity " << e;
  EXPECT_FALSE(lanes.covers_every_entity());
  // Entity 18 takes the pair path: its scratch is there.
  EXPECT_EQ(static_cast<int>(world->bonds.tx.size()), static_cast<int>(world->bonds.pairs()));
}

TEST(BondLanes, RowStripsHoldEachRowsPartnersInItsLane) {
  const auto world = mixed_world();
  const BondLanes& lanes = world->bonds.lanes;
  const BondRows& bonds = world->bonds;
  for (const int e : {3, 14, 17}) {
    const Block block = world->layout.entities[e].block;
    int rows = 0;
    for (std::uint32_t b = lanes.entity_strips[e]; b < lanes.entity_strips[e + 1]; ++b) {
      const BondLanes::RowStrip& strip = lanes.row_strips[b];
      EXPECT_EQ(strip.first_row, block.first + rows);
      rows += strip.rows;
      for (int r = 0; r < BondLanes::kLanes; ++r) {
        // Lane r's bonded partners, read back from the strip, are its row of b.
        std::vector<std::uint32_t> partners;
        std::vector<double> rest;
        for (std::uint32_t k = strip.col_begin; k < strip.col_end; ++k) {
          if (k > strip.col_begin) {
            EXPECT_LT(lanes.strip_col[k - 1], lanes.strip_col[k]);
          }
          const double l0 = lanes.strip_rest[BondLanes::kLanes * k + r];
          if (l0 < 0.0) continue;
          partners.push_back(lanes.strip_col[k] + block.first);
          rest.push_back(l0);
        }
        if (r >= strip.rows) {
          EXPECT_TRUE(partners.empty()) << "entity " << e << ", a lane past its rows";
          continue;
        }
        const int i = strip.first_row + r;
        const std::vector<std::uint32_t> row(bonds.col.begin() + bonds.row_start[i],
                                             bonds.col.begin() + bonds.row_start[i + 1]);
        const std::vector<double> row_rest(bonds.rest_sq.begin() + bonds.row_start[i],
                                           bonds.rest_sq.begin() + bonds.row_start[i + 1]);
        EXPECT_EQ(partners, row) << world->layout.describe(i);
        EXPECT_EQ(rest, row_rest) << world->layout.describe(i);
      }
    }
    EXPECT_EQ(rows, block.count) << "entity " << e;
  }
}

TEST(BondLanes, ACrowdOfCopiesNeedsNoPairScratch) {
  WorldBuilder builder;
  for (int e = 0; e < 16; ++e) {
    Placement placement;
    placement.position = Eigen::Vector3d(3.0 * e, 4.0, 0.0);
    builder.add_entity("chain" + std::to_string(e), "test",
                       std::make_shared<ChainEntity>(20, 0.3, 2.5, Eigen::Vector3d::Zero()), placement);
  }
  auto world = builder.build(WorldSettings{}), twin = builder.build(WorldSettings{});
  EXPECT_EQ(world->bonds.lanes.groups.size(), 2u);
  EXPECT_TRUE(world->bonds.tx.empty());
  EXPECT_TRUE(world->bonds.px.empty());
  // Pairs derived again (as after editing rows) drop the groups: every row
  // then takes the pair path, whose scratch is back, with the same bits.
  twin->bonds.build_pairs();
  EXPECT_TRUE(twin->bonds.lanes.groups.empty());
  EXPECT_EQ(twin->bonds.tx.size(), twin->bonds.pairs());
  for (int s = 0; s < 20; ++s) {
    step(*world);
    step(*twin);
  }
  EXPECT_EQ(std::memcmp(world->state.p.data(), twin->state.p.data(), sizeof(double) * 3 * world->moving()), 0);
}

TEST(BondLanes, EveryKernelAndCutGivesThePairPathsBits) {
  const auto world = mixed_world();
  const State& st = world->state;
  const Eigen::Matrix3Xd expected = pair_path(*world);
  const int entities = static_cast<int>(world->layout.entities.size());
  ASSERT_GE(kernels_here().size(), 1u);
  for (const Simd kernel : kernels_here()) {
    // Whole; cut at every entity (each piece one entity: every group split
    // lane by lane); cut in threes (pieces starting and ending inside groups).
    for (const int piece : {entities, 1, 3}) {
      Eigen::Matrix3Xd bond = Eigen::Matrix3Xd::Constant(3, st.moving, -7.0);
      for (int e0 = 0; e0 < entities; e0 += piece) {
        compute_entity_bonds(world->bonds, st, world->layout, e0, std::min(entities, e0 + piece), bond, kernel);
      }
      EXPECT_TRUE(same_bits(bond, expected)) << "kernel " << simd_name(kernel) << ", pieces of " << piece;
    }
  }
  // The coincident pair contributes zero, not NaN.
  EXPECT_TRUE(expected.allFinite());
}

TEST(BondLanes, EqualsTheLiteralSumInAscendingJ) {
  const auto world = mixed_world();
  const State& st = world->state;
  const DenseReference dense(*world);
  Eigen::Matrix3Xd bond(3, st.moving);
  compute_entity_bonds(world->bonds, st, world->layout, 0, static_cast<int>(world->layout.entities.size()), bond,
                       world->simd);
  int compared = 0;
  for (int i = 0; i < st.moving; ++i) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (int j = 0; j < dense.size(); ++j) {
      if (!dense.b(i, j)) continue;
      const Eigen::Vector3d d = st.p.col(j) - st.p.col(i);
      const Eigen::Vector3d d0 = st.p0.col(j) - st.p0.col(i);
      const double r2 = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
      const double rest = d0.x() * d0.x() + d0.y() * d0.y() + d0.z() * d0.z();
      const double f = r2 == 0.0 ? 0.0 : 1.0 - rest / r2;
      for (int a = 0; a < 3; ++a) b[a] += d[a] * f;
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(bond(a, i), b[a]) << world->layout.describe(i) << ", axis " << a;
    }
    ++compared;
  }
  EXPECT_EQ(compared, st.moving);
}

}  // namespace
}  // namespace sixmat::testing
