// The moving queries (StepContext::moving) against a brute-force scan of every
// moving particle, on random worlds of several in-process entities with ties,
// and a React that senses other entities giving the same bits at any thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <sixmat/simulation.h>
#include <sixmat/testing/brute_force_moving.h>
#include <sixmat/testing/dense_twin.h>

namespace {

using namespace sixmat;

// n particles on a small integer lattice (so distances tie, within and across
// entities); every third particle is a "head". With `sense`, React pulls each
// particle towards the nearest particle of another entity and Remember keeps
// what the three queries found.
class Cloud final : public Entity {
 public:
  Cloud(int n, unsigned seed, bool sense) : n_(n), seed_(seed), sense_(sense) {}
  int particle_count() const override { return n_; }
  void initial_state(EntityInit& init) const override {
    std::mt19937 rng(seed_);
    std::uniform_int_distribution<int> cell(0, 6);
    for (int i = 0; i < n_; ++i) {
      init.p0.col(i) = Eigen::Vector3d(cell(rng), 0.5 * cell(rng), cell(rng));
      init.d[i] = 0.5;
    }
  }
  bool bonded(int, int, const ConstColumns&) const override { return false; }
  CollisionFilter collision_filter(int i) const override { return {true, i % 4 != 1}; }
  bool collides_own(int i, int j, const ConstColumns&) const override { return (i + j) % 3 == 0; }
  const char* part_name(int i) const override { return i % 3 == 0 ? "head" : "body"; }

  void react(const StepContext& ctx, MutableColumns r) override {
    if (!sense_) return;
    for (int li = 0; li < n_; ++li) {
      const Eigen::Vector3d x = ctx.own.p.col(li);
      const MovingParticle near = ctx.moving->nearest(x, ctx.block);
      if (near.index >= 0) r.col(li) = 0.01 * (ctx.world.p.col(near.index) - x);
      Counter within, touching;
      ctx.moving->visit_within(x, 2.5, Block{}, within);
      ctx.moving->visit_contact_candidates(ctx.block.global(li), touching);
      r(1, li) += 1e-3 * within.sum;
      r(2, li) += 1e-3 * touching.sum;
    }
  }
  void remember(const StepContext& ctx, MutableColumns m) override {
    if (!sense_) return;
    for (int li = 0; li < n_; ++li) {
      const Eigen::Vector3d x = ctx.own.p.col(li);
      Counter within, touching;
      ctx.moving->visit_within(x, 2.5, ctx.block, within);
      ctx.moving->visit_contact_candidates(ctx.block.global(li), touching);
      m.col(li) = Eigen::Vector3d(ctx.moving->nearest(x, ctx.block).index, within.count, touching.count);
    }
  }

 private:
  // Counts the particles found and sums a hash of what each was said to be,
  // in the order visited.
  struct Counter final : MovingVisitor {
    int count = 0;
    double sum = 0.0;
    void visit(const MovingParticle& f) override {
      ++count;
      sum = 0.5 * sum + f.index + 0.1 * f.entity + (f.part[0] == 'h' ? 0.01 : 0.0);
    }
  };
  int n_;
  unsigned seed_;
  bool sense_;
};

EntityFactory cloud_factory(int n, unsigned seed, bool sense) {
  EntityFactory f;
  f.version = "1.0.0";
  f.code = "cloud";
  f.create = [=](const ParamSet&, PluginError&) -> std::shared_ptr<Entity> {
    return std::make_shared<Cloud>(n, seed, sense);
  };
  return f;
}

const char* kNames[] = {"ant", "bee", "cat", "dog"};

Simulation cloud_world(unsigned seed, int threads, bool sense, bool collide_entities = true) {
  std::string text = "[simulation]\nthreads = " + std::to_string(threads) +
                     "\ncollide_entities = " + (collide_entities ? "true" : "false") + "\n";
  LoadOptions o;
  std::mt19937 rng(seed);
  for (const char* name : kNames) {
    text += std::string("[[entity]]\nname = \"") + name + "\"\nplugin = \"python\"\n";
    o.entities[name] = cloud_factory(5 + static_cast<int>(rng() % 30), static_cast<unsigned>(rng()), sense);
  }
  return Simulation::from_text(text, "clouds.toml", o);
}

struct Record final : MovingVisitor {
  std::vector<MovingParticle> found;
  void visit(const MovingParticle& f) override { found.push_back(f); }
};

void expect_same(const MovingParticle& a, const MovingParticle& b, const std::string& where) {
  EXPECT_EQ(a.index, b.index) << where;
  if (a.index < 0 || b.index < 0) return;
  EXPECT_EQ(a.distance_sq, b.distance_sq) << where;
  EXPECT_EQ(a.entity, b.entity) << where;
  EXPECT_STREQ(a.entity_name, b.entity_name) << where;
  EXPECT_STREQ(a.part, b.part) << where;
}

void expect_same(const Record& a, const Record& b, const std::string& where) {
  ASSERT_EQ(a.found.size(), b.found.size()) << where;
  for (std::size_t k = 0; k < a.found.size(); ++k) expect_same(a.found[k], b.found[k], where);
  for (std::size_t k = 1; k < a.found.size(); ++k) EXPECT_LT(a.found[k - 1].index, a.found[k].index) << where;
}

// Every query of the kernel's grid against the brute-force scan, at the
// world's positions now.
void check_against_scan(Simulation& sim, unsigned seed) {
  const sixmat::testing::DenseTwin twin(sim);
  const Eigen::Matrix3Xd p = sim.positions();
  const int n = static_cast<int>(p.cols());
  std::vector<std::uint8_t> c(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
  for (int i = 0; i < sim.moving(); ++i) {
    for (int j = 0; j < sim.moving(); ++j) c[static_cast<std::size_t>(i) * n + j] = twin.c(i, j) ? 1 : 0;
  }
  std::vector<sixmat::testing::MovingOwner> owners;
  for (int e = 0; e < static_cast<int>(sim.entities().size()); ++e) {
    const ComponentInfo& info = sim.entities()[e];
    owners.push_back({&sim.entity_object(e), Block{info.first, info.count}, info.name});
  }
  const sixmat::testing::BruteForceMoving scan(p, sim.moving(), owners, c);
  const MovingQueries& grid = sim.moving_queries();
  ASSERT_EQ(grid.count(), sim.moving());

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 10.0);
  std::uniform_int_distribution<int> lattice(-1, 8);
  for (int q = 0; q < 300; ++q) {
    // Lattice points and half-way points tie often; others rarely.
    Eigen::Vector3d x;
    if (q % 3 == 0) x = Eigen::Vector3d(coord(rng), coord(rng), coord(rng));
    else x = Eigen::Vector3d(lattice(rng), 0.5 * lattice(rng), lattice(rng)) * (q % 3 == 1 ? 1.0 : 0.5);
    const int e = q % static_cast<int>(owners.size());
    const Block exclude = q % 2 ? owners[static_cast<std::size_t>(e)].block : Block{};
    const std::string where = "query " + std::to_string(q);
    expect_same(grid.nearest(x, exclude), scan.nearest(x, exclude), where + " nearest");
    const double r = q % 5 == 0 ? 0.0 : 0.25 * (q % 17);
    Record a, b;
    grid.visit_within(x, r, exclude, a);
    scan.visit_within(x, r, exclude, b);
    expect_same(a, b, where + " within " + std::to_string(r));
  }
  std::size_t touching = 0;
  for (int i = -1; i <= sim.moving(); ++i) {
    Record a, b;
    grid.visit_contact_candidates(i, a);
    scan.visit_contact_candidates(i, b);
    expect_same(a, b, "contact candidates of " + std::to_string(i));
    touching += a.found.size();
  }
  EXPECT_GT(touching, 0u);  // the worlds are dense enough to have some
}

TEST(MovingQueries, EqualABruteForceScanOnRandomWorlds) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Simulation sim = cloud_world(seed, 1 + static_cast<int>(seed % 3), false, seed % 2 == 0);
    check_against_scan(sim, seed);
    sim.step(7);  // positions off the lattice, the grid built afresh
    check_against_scan(sim, seed + 100);
  }
}

TEST(MovingQueries, FindNothingWhereThereIsNothing) {
  Simulation sim = cloud_world(3, 1, false);
  const MovingQueries& grid = sim.moving_queries();
  const Block all{0, sim.moving()};
  EXPECT_EQ(grid.nearest(Eigen::Vector3d(1, 2, 3), all).index, -1);
  Record none;
  grid.visit_within(Eigen::Vector3d(1, 2, 3), 100.0, all, none);
  grid.visit_within(Eigen::Vector3d(1, 2, 3), -1.0, Block{}, none);
  EXPECT_TRUE(none.found.empty());
  // Far outside the grid, the nearest is still found.
  const MovingParticle far = grid.nearest(Eigen::Vector3d(1e6, -1e6, 3), Block{});
  EXPECT_GE(far.index, 0);
}

TEST(MovingQueries, FollowEditedPositionsAndBoxesTooWideForADouble) {
  Simulation sim = cloud_world(4, 1, false);
  Eigen::Matrix3Xd p = sim.positions().leftCols(2);
  p.col(0) = Eigen::Vector3d(-1e308, 0, 0);
  p.col(1) = Eigen::Vector3d(1e308, 5, 0);
  sim.set_positions(0, p);
  check_against_scan(sim, 4);
  const MovingParticle near = sim.moving_queries().nearest(Eigen::Vector3d(1e308, 5, 0), Block{});
  EXPECT_EQ(near.index, 1);
}

TEST(MovingQueries, ASensingReactGivesTheSameBitsAtAnyThreadCount) {
  std::string first;
  for (const int threads : {1, 2, 3}) {
    Simulation sim = cloud_world(11, threads, true);
    sim.step(40);
    const std::string state = sim.state_csv();
    if (threads == 1) {
      first = state;
      // The memory holds what Remember found: some particle did sense another.
      EXPECT_GT(sim.memory().row(1).maxCoeff(), 0.0);
    } else {
      EXPECT_EQ(state, first) << threads << " threads";
    }
  }
}

TEST(MovingQueries, ASensingReactFollowsTheDenseTwin) {
  Simulation sim = cloud_world(5, 2, true);
  sixmat::testing::DenseTwin dense(sim);
  sim.step(30);
  dense.run(30);
  EXPECT_LE(sixmat::testing::max_relative_deviation(sim, dense), 1e-12);
  EXPECT_EQ(sim.memory(), dense.m().leftCols(sim.moving()));
}

}  // namespace
