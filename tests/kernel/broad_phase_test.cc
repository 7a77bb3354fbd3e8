// The broad phase at scale: rows rebuilt per particle, and entities
// far from every other kept out of the moving grid, entering it below
// 2 + skin and leaving above 2 + 2 skin. Shuttles meet, part and meet again,
// so entities enter and leave the grid many times; at every step every pair
// with c_ij = 1 closer than 2 must be a candidate (the dense c decides), and
// the kernel must agree with the dense twin to round-off, and the moving
// queries' contact candidates of each particle be those pairs of its row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dense_reference.h"
#include "scenes.h"
#include "step/paper_step.h"
#include "integrators/step.h"

namespace sixmat::testing {
namespace {

// A short rod of n particles along x, 0.3 apart, bonded within 1: it is
// driven along x by R = +-a, the sign flipping every `period` steps (d = 0.5,
// so it travels at 2a t = 0.1 per step). With own_pairs, particles more than
// 1.5 apart in p0 collide with each other (a worm-like own rule); without, it
// collides only with terrain and others (a Roller-like one).
class Shuttle final : public Entity {
 public:
  Shuttle(int n, double a, int period, bool own_pairs) : n_(n), a_(a), period_(period), own_(own_pairs) {}
  int particle_count() const override { return n_; }
  void initial_state(EntityInit& init) const override {
    for (int i = 0; i < n_; ++i) {
      init.p0.col(i) = Eigen::Vector3d(0.3 * i, 0.05 * (i % 3), 0.0);
      init.d[i] = 0.5;
    }
  }
  bool bonded(int i, int j, const ConstColumns& p0) const override {
    const double r = (p0.col(i) - p0.col(j)).norm();
    return 0.0 < r && r < 1.0;
  }
  CollisionFilter collision_filter(int) const override { return {true, true}; }
  bool collides_own(int i, int j, const ConstColumns& p0) const override {
    return own_ && (p0.col(i) - p0.col(j)).norm() > 1.5;
  }
  void react(const StepContext& ctx, MutableColumns r) override {
    const double s = (ctx.step / period_) % 2 == 0 ? 1.0 : -1.0;
    r.setZero();
    r.row(0).setConstant(s * a_);
  }
  void remember(const StepContext&, MutableColumns) override {}

 private:
  int n_;
  double a_;
  int period_;
  bool own_;
};

// Pairs of shuttles facing each other across x (one pair with own pairs),
// closing and parting by 0.2 per step, over a flat road; in the third pair
// one shuttle stands still (R = 0), so its rows and grid entries change only
// because the other comes near and goes away.
std::unique_ptr<World> shuttles_world() {
  WorldBuilder builder;
  for (int k = 0; k < 3; ++k) {
    for (int side : {-1, 1}) {
      Placement placement;
      // Gap 8 + 0.74 k between the rods' ends; 4.4 where one stands still.
      const double half_gap = k == 2 ? 2.2 : 4.0 + 0.37 * k;
      placement.position = Eigen::Vector3d(side * half_gap - (side > 0 ? 0.0 : 3.0), 3.5, 12.0 * k);
      builder.add_entity("shuttle" + std::to_string(k) + (side < 0 ? "w" : "e"), "test",
                         std::make_shared<Shuttle>(11, k == 2 && side < 0 ? 0.0 : 5.0 * -side, 40 + 7 * k, k == 1),
                         placement);
    }
  }
  builder.add_terrain("road", "test", std::make_shared<PointsTerrain>(flat_points(30, 40, 1.0, 2.0, -15, -5)));
  return builder.build(WorldSettings{});
}

struct CandidateList final : MovingVisitor {
  std::vector<int> indices;
  void visit(const MovingParticle& f) override { indices.push_back(f.index); }
};

TEST(BroadPhase, EntitiesMeetPartAndMeetAgainWithCompleteLists) {
  auto world = shuttles_world();
  DenseReference dense(*world);
  const int moving = world->moving(), n = world->size();
  int bad = 0, meetings = 0, still_meetings = 0;
  bool were_close = false, were_still_close = false;
  for (int s = 0; s < 600; ++s) {
    evaluate_forces(*world);
    const auto& p = world->state.p;
    bool close = false, still_close = false;
    for (int i = 0; i < moving; ++i) {
      const auto& mr = world->contacts.moving_row(i);
      bad += !std::is_sorted(mr.begin(), mr.end()) || std::adjacent_find(mr.begin(), mr.end()) != mr.end();
      for (int j = 0; j < n; ++j) {
        if (j == i || !dense.c(i, j)) continue;
        const double r2 = (p.col(j) - p.col(i)).squaredNorm();
        if (!(r2 < 4.0)) continue;
        const bool other_entity = j < moving && world->layout.owner[i] != world->layout.owner[j];
        close = close || other_entity;
        still_close = still_close || (other_entity && world->layout.owner[i] >= 4);
        const auto& row = j < moving ? mr : world->contacts.terrain_row(i);
        if (!std::binary_search(row.begin(), row.end(), static_cast<std::uint32_t>(j))) {
          ADD_FAILURE() << "step " << s << ": " << i << " -> " << j << " at " << std::sqrt(r2) << " missing";
          ++bad;
        }
      }
    }
    ASSERT_EQ(bad, 0) << "step " << s;
    // The moving queries' contact candidates are the rows' pairs closer than 2.
    world->moving_index.begin_step(world->state, world->layout, world->collisions);
    for (int i = 0; i < moving; ++i) {
      CandidateList listed;
      world->moving_index.visit_contact_candidates(i, listed);
      std::vector<int> in_row;
      for (const std::uint32_t j : world->contacts.moving_row(i)) {
        const double r2 = (p.col(j) - p.col(i)).squaredNorm();
        if (0.0 < r2 && r2 < 4.0 && world->collisions.moving_pair(world->state, i, static_cast<int>(j))) {
          in_row.push_back(static_cast<int>(j));
        }
      }
      ASSERT_EQ(listed.indices, in_row) << "step " << s << " particle " << i;
    }
    meetings += close && !were_close;
    were_close = close;
    still_meetings += still_close && !were_still_close;
    were_still_close = still_close;
    step(*world);
    dense.step();
  }
  // Several separate meetings: entities entered and left the grid repeatedly.
  EXPECT_GE(meetings, 4);
  EXPECT_GE(still_meetings, 2) << "the standing shuttle was never met";
  EXPECT_LE(max_relative_deviation(*world, dense), 1e-12);
}

}  // namespace
}  // namespace sixmat::testing
