#include "run_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "placement_checks.h"

namespace sixmat::conform {

namespace {

namespace fs = std::filesystem;

// Steps before the checkpoint, and after it on both sides.
constexpr std::int64_t kBeforeCheckpoint = 150, kAfterCheckpoint = 150;

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// The first column of `a` (3 x n) that is not finite, or -1.
int first_non_finite(const Eigen::Ref<const Eigen::Matrix3Xd>& a) {
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    if (!a.col(i).allFinite()) return static_cast<int>(i);
  }
  return -1;
}

// An entity whose every particle is this far below the road's lowest has
// fallen off it: what it does in the void is not what the runs are about
// (Roller's drive spins its wheels apart there).
constexpr double kFallenBelow = 10.0;
constexpr std::int64_t kFallCheckEvery = 10;

Outcome run_on_road(const Subject& s, const Placement& at) {
  const testing::OneEntityWorld w = s.world(at);
  Simulation sim = testing::load(w);
  const Eigen::Vector3d start = testing::centroid(sim);
  const double floor = sim.positions().rightCols(sim.particles() - sim.moving()).row(1).minCoeff() - kFallenBelow;
  std::int64_t fell_at = -1;
  try {
    while (sim.step_count() < s.options.steps && fell_at < 0) {
      sim.step(std::min(kFallCheckEvery, s.options.steps - sim.step_count()));
      if (testing::entity_positions(sim).row(1).maxCoeff() < floor) fell_at = sim.step_count();
    }
  } catch (const SimulationError& e) {
    return fail(placement_text(w) + ": " + e.what());
  }
  const int moving = sim.moving();
  for (const auto& [what, a] : {std::pair{"position", sim.positions()}, std::pair{"velocity", sim.velocities()},
                                std::pair{"memory", sim.memory()}}) {
    const int i = first_non_finite(a.leftCols(moving));
    if (i >= 0) return fail(placement_text(w) + ": after " + std::to_string(s.options.steps) + " steps, " + sim.describe(i) + ": " + what + " is not finite");
  }
  const double moved = (testing::centroid(sim) - start).norm();
  if (fell_at >= 0) {
    return pass(std::to_string(fell_at) + " steps " + placement_text(w) +
                ": finite, no bond beyond the runaway limit of 10 (L + 1), until it had fallen off the road (every "
                "particle " + sci(kFallenBelow) + " below its lowest), where the run stops");
  }
  return pass(std::to_string(s.options.steps) + " steps " + placement_text(w) +
              ": finite, no bond beyond the runaway limit of 10 (L + 1); the centroid moved " + sci(moved));
}

Outcome dense_twin(const Subject& s, const Placement& at) {
  const testing::OneEntityWorld w = s.world(at);
  Simulation sim = testing::load(w);
  testing::DenseTwin dense(sim);
  double worst = 0.0;
  for (std::int64_t k = 1; k <= s.options.dense_steps; ++k) {
    try {
      sim.step(1);
    } catch (const SimulationError& e) {
      return fail(placement_text(w) + ": " + e.what());
    }
    dense.step();
    const double dev = testing::max_relative_deviation(sim, dense);
    if (!(dev <= s.options.tolerance)) {
      int worst_i = 0;
      double worst_d = -1.0;
      for (int i = 0; i < sim.moving(); ++i) {
        const double d = (sim.positions().col(i) - dense.p().col(i)).norm() / std::max(1.0, dense.p().col(i).norm());
        if (!(d <= worst_d)) {
          worst_d = d;
          worst_i = i;
        }
      }
      return fail(placement_text(w) + ": step " + std::to_string(k) + ": " + sim.describe(worst_i) +
                  " is " + sci(dev) + " from the dense twin (limit " + sci(s.options.tolerance) + ")");
    }
    worst = std::max(worst, dev);
  }
  const std::string how = worst == 0.0 ? "the dense twin's positions to the bit at every step"
                                        : "within " + sci(worst) + " of the dense twin at every step";
  return pass(std::to_string(s.options.dense_steps) + " steps " + placement_text(w) + ": " + how +
              " (docs/model.md section 7: limit " + sci(s.options.tolerance) + ")");
}

// A scratch folder removed when the check ends.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string t = (fs::temp_directory_path() / "sixmat_conform_XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("cannot make a scratch folder in " + fs::temp_directory_path().string());
    path = t;
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

Outcome checkpoint(const Subject& s) {
  const Placement at = placements().front();
  Simulation first = s.load(at);
  first.step(kBeforeCheckpoint);
  ScratchFolder dir;
  const fs::path file = dir.path / "conform.ckpt";
  first.checkpoint(file);
  const Eigen::Matrix3Xd memory_then = first.memory();
  first.step(kAfterCheckpoint);
  LoadOptions options;
  options.plugin_path = s.options.plugin_path;
  Simulation resumed = Simulation::resume(file, options);
  if (resumed.step_count() != kBeforeCheckpoint) {
    return fail("resumed at step " + std::to_string(resumed.step_count()) + ", not " + std::to_string(kBeforeCheckpoint));
  }
  const testing::StateDifference m = testing::compare_columns("m", memory_then, resumed.memory());
  if (!m.same) return fail("the resumed memory differs from the checkpointed: " + m.describe());
  resumed.step(kAfterCheckpoint);
  const testing::StateDifference d = testing::compare_states(first, resumed);
  if (!d.same) {
    return fail("after " + std::to_string(kAfterCheckpoint) + " more steps, the resumed run differs: " + d.describe());
  }
  return pass("checkpoint at step " + std::to_string(kBeforeCheckpoint) + ": the memory came back bit for bit, and " +
              std::to_string(kAfterCheckpoint) + " more steps gave the uninterrupted run's bits");
}

Outcome observables(const Subject& s) {
  Simulation sim = s.load(placements().front());
  std::size_t count = 0;
  for (std::int64_t steps : {0, 1, 100}) {
    sim.step(steps);
    std::vector<std::pair<std::string, double>> obs;
    try {
      obs = sim.observables(0);  // each value checked finite
    } catch (const SimulationError& e) {
      return fail(e.what());
    }
    for (std::size_t k = 0; k < obs.size(); ++k) {
      if (obs[k].first.empty()) return fail("step " + std::to_string(sim.step_count()) + ": observable " + std::to_string(k) + " has no name");
      for (std::size_t j = 0; j < k; ++j) {
        if (obs[j].first == obs[k].first) return fail("observables " + std::to_string(j) + " and " + std::to_string(k) + " are both named '" + obs[k].first + "'");
      }
    }
    count = obs.size();
  }
  if (count == 0) return pass("the entity reports no observables");
  return pass(std::to_string(count) + " observables, each named once and finite at steps 0, 1 and 101");
}

Outcome overlays(const Subject& s) {
  Simulation sim = s.load(placements().front());
  std::size_t count = 0;
  for (std::int64_t steps : {0, 1, 100}) {
    sim.step(steps);
    std::vector<OverlayLine> lines;
    try {
      lines = sim.overlays(0);
    } catch (const SimulationError& e) {
      return fail(e.what());
    }
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const OverlayLine& l = lines[k];
      for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(l.from[a]) || !std::isfinite(l.to[a])) {
          return fail("step " + std::to_string(sim.step_count()) + ": overlay " + std::to_string(k) + " has a coordinate that is not finite");
        }
      }
      if (l.hit != 0 && l.hit != 1) return fail("overlay " + std::to_string(k) + ": hit is " + std::to_string(l.hit) + ", neither 0 nor 1");
    }
    count = lines.size();
  }
  if (count == 0) return pass("the entity draws no overlays");
  return pass(std::to_string(count) + " overlay lines, finite at steps 0, 1 and 101");
}

}  // namespace

void add_run_checks(const Subject& s, std::vector<Check>& out) {
  // A world steps the entity: its object must be made, its initial state
  // good and its calls confined to their blocks (a write outside one
  // corrupts the kernel's own buffers).
  std::vector<std::string> world = kWorldNeeds;
  world.insert(world.end(), {"react:own_block", "remember:own_block"});
  std::vector<std::string> repeatable = world;  // comparisons between runs need the same calls to give the same
  repeatable.insert(repeatable.end(), {"react:deterministic", "remember:deterministic"});
  for (const Placement& at : placements()) {
    out.push_back({"run:" + placement_name(at), world, [&s, at] { return run_on_road(s, at); }});
  }
  for (const Placement& at : placements()) {
    out.push_back({"dense:" + placement_name(at), repeatable, [&s, at] { return dense_twin(s, at); }});
  }
  out.push_back({"checkpoint:memory", repeatable, [&s] { return checkpoint(s); }});
  out.push_back({"outputs:observables", world, [&s] { return observables(s); }});
  out.push_back({"outputs:overlays", world, [&s] { return overlays(s); }});
}

}  // namespace sixmat::conform
