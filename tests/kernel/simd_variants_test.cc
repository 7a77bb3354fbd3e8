// Every SIMD variant this CPU runs (core/simd.h) steps a world to the same
// bits as the baseline: a chain alone (row strips), an all-to-all body, and
// a crowd of copies (lane groups, several pieces), on one and two threads.
// And SIXMAT_SIMD: its names, and a clear refusal of anything else.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

#include "integrators/step.h"
#include "scenes.h"

namespace sixmat::testing {
namespace {

constexpr int kSteps = 300;

std::unique_ptr<World> crowd_world(int threads) {
  WorldBuilder builder;
  for (int e = 0; e < 19; ++e) {
    Placement placement;
    placement.position = Eigen::Vector3d(1.5 * (e % 5), 3.6 + 0.1 * (e % 3), 20.0 * (e / 5));
    builder.add_entity("chain" + std::to_string(e), "test",
                       std::make_shared<ChainEntity>(62, 0.3, 2.5, Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d(0.002 * (e % 5), -0.05, 0.0)),
                       placement);
  }
  builder.add_terrain("flat", "test", std::make_shared<PointsTerrain>(flat_points(10, 90, 1.0, 2.0, -2.0, -20.0)));
  WorldSettings settings;
  settings.threads = threads;
  return builder.build(settings);
}

bool same_bits(const StateColumns& a, const StateColumns& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

void expect_variants_agree(const std::function<std::unique_ptr<World>()>& make) {
  auto reference = make();
  reference->simd = Simd::Baseline;
  run(*reference, kSteps);
  int compared = 0;
  for (const Simd simd : kSimdVariants) {
    if (simd == Simd::Baseline || !simd_runs_here(simd)) continue;
    auto world = make();
    world->simd = simd;
    run(*world, kSteps);
    EXPECT_TRUE(same_bits(world->state.p, reference->state.p)) << simd_name(simd);
    EXPECT_TRUE(same_bits(world->state.v, reference->state.v)) << simd_name(simd);
    EXPECT_TRUE(same_bits(world->state.m, reference->state.m)) << simd_name(simd);
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "this CPU runs only the baseline variant";
}

TEST(SimdVariants, ChainAloneSameBits) {
  expect_variants_agree([] { return chain_scene(1800, 1); });
}

TEST(SimdVariants, AllToAllBodySameBits) {
  expect_variants_agree([] { return all_to_all_scene(1800, 1); });
}

TEST(SimdVariants, CrowdOfCopiesSameBitsOnOneAndTwoThreads) {
  expect_variants_agree([] { return crowd_world(1); });
  expect_variants_agree([] { return crowd_world(2); });
}

// Sets SIXMAT_SIMD for the scope, then restores what it was.
class ScopedSimd {
 public:
  explicit ScopedSimd(const char* value) {
    if (const char* old = std::getenv("SIXMAT_SIMD")) old_ = old, had_ = true;
    setenv("SIXMAT_SIMD", value, 1);
  }
  ~ScopedSimd() {
    if (had_) {
      setenv("SIXMAT_SIMD", old_.c_str(), 1);
    } else {
      unsetenv("SIXMAT_SIMD");
    }
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(SimdVariants, EnvironmentNamesAVariantOrIsRefused) {
  {
    ScopedSimd s("");
    EXPECT_EQ(simd_from_environment(), widest_simd());
  }
  for (const Simd simd : kSimdVariants) {
    ScopedSimd s(simd_name(simd));
    if (simd_runs_here(simd)) {
      EXPECT_EQ(simd_from_environment(), simd);
      EXPECT_EQ(chain_scene(200, 1)->simd, simd);
    } else {
      EXPECT_THROW(simd_from_environment(), std::invalid_argument);
    }
  }
  ScopedSimd s("sse9");
  try {
    simd_from_environment();
    ADD_FAILURE() << "no error for SIXMAT_SIMD=sse9";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SIXMAT_SIMD='sse9'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("baseline, avx2 or avx512"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sixmat::testing
