// An entity's `velocity`, `state` and `jitter` (docs/world_format.md section
// 2): what each adds to the placed plugin state, bit for bit; a start state
// that a file holds of another shape, or not at all, refused file:line; the
// jitter's stream the same for a seed on every run and machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/initial_motion.h"
#include "entity_tables.h"
#include "scene_test_util.h"
#include "state_file.h"
#include "integrators/step.h"

namespace sixmat {
namespace {

using test::kTwoEntities;

std::unique_ptr<World> build(const std::string& text, const Overrides& overrides = {}) {
  PluginRegistry registry = test::build_tree_registry();
  return build_world(read_world_text(text, "world.toml", registry, {}, overrides));
}

Eigen::Matrix3Xd cols(const StateColumns& a, const EntitySlot& e) { return a.middleCols(e.block.first, e.block.count); }

bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

std::string scratch(const std::string& name) { return std::string(SIXMAT_TEST_SCRATCH_DIR) + "/" + name; }

// The CSV of `sixmat run --dump-state` for `world`.
std::string dump(const World& world) {
  std::string out = "index,entity,local,x,y,z,vx,vy,vz,mx,my,mz\n";
  char buf[512];
  const State& st = world.state;
  for (int g = 0; g < world.moving(); ++g) {
    const EntitySlot& e = world.layout.entity_of(g);
    std::snprintf(buf, sizeof buf, "%d,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", g,
                  e.name.c_str(), g - e.block.first, st.p(0, g), st.p(1, g), st.p(2, g), st.v(0, g), st.v(1, g),
                  st.v(2, g), st.m(0, g), st.m(1, g), st.m(2, g));
    out += buf;
  }
  return out;
}

void write(const std::string& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::string error_of(const std::string& text, const Overrides& overrides) {
  try {
    build(text, overrides);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

// --- velocity ----------------------------------------------------------------------

TEST(InitialVelocity, AddedToEveryParticleOfItsEntity) {
  auto plain = build(kTwoEntities);
  auto moving = build(kTwoEntities, {{"entity.roller.velocity", "[1.5, 0, -2]"}});
  const EntitySlot& roller = moving->layout.entities[0];
  const Eigen::Matrix3Xd v = cols(moving->state.v, roller);
  for (int i = 0; i < v.cols(); ++i) EXPECT_EQ(v.col(i), Eigen::Vector3d(1.5, 0, -2)) << i;
  EXPECT_TRUE(cols(moving->state.v, moving->layout.entities[1]).isZero());  // the worm's own
  EXPECT_TRUE(same_bits(cols(moving->state.p, roller), cols(plain->state.p, plain->layout.entities[0])));
  // And it moves the entity: after a step the roller is elsewhere.
  step(*moving);
  step(*plain);
  EXPECT_FALSE(same_bits(cols(moving->state.p, roller), cols(plain->state.p, plain->layout.entities[0])));
}

TEST(InitialVelocity, ZeroChangesNothing) {
  auto plain = build(kTwoEntities);
  auto zero = build(kTwoEntities, {{"entity.roller.velocity", "[0, 0, 0]"}, {"entity.worm.jitter.position", "0"}});
  for (int s = 0; s < 10; ++s) {
    step(*plain);
    step(*zero);
  }
  EXPECT_TRUE(same_bits(plain->state.p, zero->state.p));
  EXPECT_TRUE(same_bits(plain->state.v, zero->state.v));
}

// --- state -------------------------------------------------------------------------

TEST(StartState, StartsFromADumpOfTheSameEntity) {
  auto first = build(kTwoEntities);
  for (int s = 0; s < 30; ++s) step(*first);
  const std::string file = scratch("start_state.csv");
  write(file, dump(*first));
  auto second = build(kTwoEntities, {{"entity.worm.state", "\"" + file + "\""}});
  const EntitySlot& worm = second->layout.entities[1];
  EXPECT_TRUE(same_bits(cols(second->state.p, worm), cols(first->state.p, first->layout.entities[1])));
  EXPECT_TRUE(same_bits(cols(second->state.v, worm), cols(first->state.v, first->layout.entities[1])));
  EXPECT_TRUE(same_bits(cols(second->state.m, worm), cols(first->state.m, first->layout.entities[1])));
  // p0, the shape the bonds' rest lengths come from, is the plugin's placed one.
  EXPECT_TRUE(same_bits(second->state.p0.middleCols(worm.block.first, worm.block.count),
                        first->state.p0.middleCols(worm.block.first, worm.block.count)));
  // The roller keeps its plugin's state.
  auto plain = build(kTwoEntities);
  EXPECT_TRUE(same_bits(cols(second->state.p, second->layout.entities[0]), cols(plain->state.p, plain->layout.entities[0])));
}

TEST(StartState, ARelativePathIsTakenFromTheWorldFilesFolder) {
  auto first = build(kTwoEntities);
  write(scratch("relative_state.csv"), dump(*first));
  const std::string world = scratch("relative_world.toml");
  std::string text = kTwoEntities;
  text.replace(text.find("name = \"worm\""), 13, "name = \"worm\"\nstate = \"relative_state.csv\"");
  write(world, text);
  PluginRegistry registry = test::build_tree_registry();
  EXPECT_NO_THROW(build_world(read_world_file(world, registry)));
}

TEST(StartState, ShapeAndContentErrorsNameFileAndLine) {
  auto first = build(kTwoEntities);
  const std::string good = dump(*first);
  const std::string header = good.substr(0, good.find('\n') + 1);
  struct Case {
    std::string name, text, expected;
  };
  // Rows of the worm only, cut or changed.
  std::string worm_rows;
  for (std::size_t at = good.find(",worm,"); at != std::string::npos; at = good.find(",worm,", at + 1)) {
    const std::size_t begin = good.rfind('\n', at) + 1;
    worm_rows += good.substr(begin, good.find('\n', at) + 1 - begin);
  }
  std::string short_file = header;  // its first 9 rows
  for (std::size_t at = 0, k = 0; k < 9; ++k) {
    const std::size_t end = worm_rows.find('\n', at) + 1;
    short_file += worm_rows.substr(at, end - at);
    at = end;
  }
  const std::vector<Case> cases = {
      {"short.csv", short_file, ":10: the file holds 9 rows of entity 'worm'; it has 62 particles"},
      {"header.csv", "i,entity\n", ":1: expected the header 'index,entity,local,x,y,z,vx,vy,vz,mx,my,mz'"},
      {"fields.csv", header + "0,worm,0,1,2,3\n", ":2: 6 fields; a row has 12"},
      {"nan.csv", header + "0,worm,0,1,2,nan,0,0,0,0,0,0\n", ":2: 'z' must be a finite number, not 'nan'"},
      {"word.csv", header + "0,worm,0,1,2,3,0,zero,0,0,0,0\n", ":2: 'vy' must be a finite number, not 'zero'"},
      {"order.csv", header + "0,worm,1,1,2,3,0,0,0,0,0,0\n", ":2: entity 'worm' row with local 1, expected 0"},
      {"local.csv", header + "0,worm,-1,1,2,3,0,0,0,0,0,0\n", ":2: 'local' must be a whole number, not '-1'"},
      {"other.csv", header + "0,snake,0,1,2,3,0,0,0,0,0,0\n", ": no rows of entity 'worm' (entities in the file: snake)"},
      {"long.csv", header + std::string(2000, '1') + "\n", ":2: a line of more than 1024 bytes"},
      {"empty.csv", "", ": empty; expected a --dump-state file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string file = scratch(c.name);
    write(file, c.text);
    const std::string got = error_of(kTwoEntities, {{"entity.worm.state", "\"" + file + "\""}});
    EXPECT_NE(got.find(file + c.expected), std::string::npos) << "expected: " << file + c.expected << "\n got: " << got;
  }
  // More rows than particles: the roller's file given to the worm's copy named alike.
  std::string extra = header + worm_rows;
  extra += "999,worm,62,1,2,3,0,0,0,0,0,0\n";
  write(scratch("extra.csv"), extra);
  const std::string got = error_of(kTwoEntities, {{"entity.worm.state", "\"" + scratch("extra.csv") + "\""}});
  EXPECT_NE(got.find("entity 'worm' has 62 particles; the file holds more rows of it"), std::string::npos) << got;
}

TEST(StartState, AMissingFileIsNamedWhereItWasGiven) {
  const std::string got = error_of(kTwoEntities, {{"entity.worm.state", "no_such.csv"}});
  EXPECT_EQ(got, "--set entity.worm.state=no_such.csv: cannot open the state file 'no_such.csv' (No such file or directory)");
}

TEST(StartState, TheKernelRefusesAStateOfAnotherSize) {
  InitialMotion m;
  auto s = std::make_shared<StartState>();
  s->p.setZero(3, 4);
  s->v.setZero(3, 4);
  s->m.setZero(3, 4);
  m.state = s;
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, 5), v = p, mem = p;
  EXPECT_THROW(m.apply(p, v, mem), std::invalid_argument);
}

// --- jitter ------------------------------------------------------------------------

TEST(Jitter, SplitMix64IsTheReferenceGenerator) {
  // The published stream (Steele, Lea, Flood 2014; Vigna's splitmix64.c).
  SplitMix64 zero(0);
  EXPECT_EQ(zero.next(), 0xe220a8397b1dcdafULL);
  SplitMix64 seven(7);
  EXPECT_EQ(seven.next(), 0x63cbe1e459320dd7ULL);
  EXPECT_EQ(seven.next(), 0x044c3cd7f43c661cULL);
  EXPECT_EQ(seven.next(), 0xe6984080bab12a02ULL);
  SplitMix64 u(7);
  const double x = u.symmetric(0.05);  // (2 u - 1) a with u = (z >> 11) 2^-53
  EXPECT_EQ(x, 0.05 * (2.0 * static_cast<double>(0x63cbe1e459320dd7ULL >> 11) * 0x1.0p-53 - 1.0));
}

TEST(Jitter, SameSeedSameBitsOtherSeedOtherBits) {
  const Overrides a = {{"entity.worm.jitter", "{ position = 0.05, velocity = 0.01, seed = 7 }"}};
  const Overrides b = {{"entity.worm.jitter", "{ position = 0.05, velocity = 0.01, seed = 8 }"}};
  auto w1 = build(kTwoEntities, a), w2 = build(kTwoEntities, a), w3 = build(kTwoEntities, b);
  auto plain = build(kTwoEntities);
  const EntitySlot& worm = w1->layout.entities[1];
  EXPECT_TRUE(same_bits(w1->state.p, w2->state.p));
  EXPECT_TRUE(same_bits(w1->state.v, w2->state.v));
  EXPECT_FALSE(same_bits(cols(w1->state.p, worm), cols(w3->state.p, worm)));
  EXPECT_FALSE(same_bits(cols(w1->state.v, worm), cols(w3->state.v, worm)));
  // Within the amplitudes, per component; p0 (the rest shape) untouched.
  const Eigen::Matrix3Xd dp = cols(w1->state.p, worm) - cols(plain->state.p, worm);
  EXPECT_LE(dp.cwiseAbs().maxCoeff(), 0.05);
  EXPECT_GT(dp.cwiseAbs().maxCoeff(), 0.04);  // 186 draws: one of them near the edge
  EXPECT_LE(cols(w1->state.v, worm).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_TRUE(same_bits(w1->state.p0, plain->state.p0));
  // The roller has none.
  EXPECT_TRUE(same_bits(cols(w1->state.p, w1->layout.entities[0]), cols(plain->state.p, plain->layout.entities[0])));
  // And the runs stay apart and alike as they go.
  for (int s = 0; s < 20; ++s) {
    step(*w1);
    step(*w2);
  }
  EXPECT_TRUE(same_bits(w1->state.p, w2->state.p));
}

TEST(Jitter, TheDrawsAreThoseOfTheDocumentedStream) {
  auto plain = build(kTwoEntities);
  auto jittered = build(kTwoEntities, {{"entity.roller.jitter", "{ position = 0.05, velocity = 0.02, seed = 11 }"}});
  const EntitySlot& roller = jittered->layout.entities[0];
  SplitMix64 rng(11);
  for (int i = 0; i < roller.block.count; ++i) {
    const int g = roller.block.first + i;
    for (int a = 0; a < 3; ++a) ASSERT_EQ(jittered->state.p(a, g), plain->state.p(a, g) + rng.symmetric(0.05)) << i;
    for (int a = 0; a < 3; ++a) ASSERT_EQ(jittered->state.v(a, g), 0.0 + rng.symmetric(0.02)) << i;
  }
}

TEST(Jitter, CopiesOfAReplicateDrawTheirOwn) {
  const auto crowd = [](int seed) {
    return R"(
[[entity]]
name = "crowd"
plugin = "inchworm"
replicate = { count = [2, 1, 1], offset = [0, 0, 0] }
jitter = { position = 0.1, seed = )" +
           std::to_string(seed) + " }\n";
  };
  auto plain = build(R"(
[[entity]]
name = "crowd"
plugin = "inchworm"
)");
  auto w = build(crowd(5));
  const EntitySlot &a = w->layout.entities[0], &b = w->layout.entities[1];
  EXPECT_FALSE(same_bits(cols(w->state.p, a), cols(w->state.p, b)));  // at one place, jittered apart
  // Copy k draws from h(h(seed) xor k), h(x) the first draw from state x.
  const EntitySlot& lone = plain->layout.entities[0];
  for (int k = 0; k < 2; ++k) {
    const EntitySlot& copy = w->layout.entities[static_cast<std::size_t>(k)];
    SplitMix64 rng(SplitMix64(SplitMix64(5).next() ^ static_cast<std::uint64_t>(k)).next());
    for (int i = 0; i < copy.block.count; ++i) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(w->state.p(c, copy.block.first + i), plain->state.p(c, lone.block.first + i) + rng.symmetric(0.1))
            << "copy " << k << " particle " << i;
      }
      for (int c = 0; c < 3; ++c) rng.symmetric(0.0);  // the velocity's draws, of amplitude 0
    }
  }
  // Seed 5's copy 1 is not seed 6's copy 0 (nor any copy of it).
  auto next = build(crowd(6));
  for (const EntitySlot& e : next->layout.entities) {
    EXPECT_FALSE(same_bits(cols(w->state.p, b), cols(next->state.p, e)));
  }
}

TEST(Jitter, NoTwoSeedCopyPairsShareAStream) {
  // The streams of seeds 0..63 times copies 0..63 start at 4096 distinct
  // states, none within the first 1000 draws of another (so no stream is
  // another's shifted by a few draws, as seed + copy made them).
  std::vector<std::uint64_t> starts;
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    for (long long k = 0; k < 64; ++k) starts.push_back(replica_jitter_seed(seed, k));
  }
  std::sort(starts.begin(), starts.end());
  EXPECT_EQ(std::adjacent_find(starts.begin(), starts.end()), starts.end());
  constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;  // a stream's state advances by this per draw
  std::uint64_t inverse = kGamma;  // gamma is odd: Newton's iteration gives its inverse mod 2^64
  for (int r = 0; r < 6; ++r) inverse *= 2 - kGamma * inverse;
  ASSERT_EQ(kGamma * inverse, 1u);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    for (std::size_t j = 0; j < starts.size(); ++j) {
      // (b - a) / gamma below 1000 (mod 2^64): b is a's state that many draws on.
      if (i != j) {
        ASSERT_GE((starts[j] - starts[i]) * inverse, 1000u) << i << " " << j;
      }
    }
  }
}

TEST(Jitter, Errors) {
  EXPECT_NE(error_of(kTwoEntities, {{"entity.worm.jitter.position", "0.1"}}).find("'jitter' needs a 'seed'"),
            std::string::npos);
  EXPECT_NE(error_of(kTwoEntities, {{"entity.worm.jitter", "5"}}).find("'jitter' must be a table"), std::string::npos);
  EXPECT_NE(error_of(kTwoEntities, {{"entity.worm.jitter", "{ position = -1, seed = 1 }"}}).find("'jitter.position'"),
            std::string::npos);
  EXPECT_NE(error_of(kTwoEntities, {{"entity.worm.jitter", "{ position = 1, seed = -1 }"}}).find("'jitter.seed'"),
            std::string::npos);
}

}  // namespace
}  // namespace sixmat
