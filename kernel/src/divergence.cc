#include "divergence.h"

#include <atomic>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "method_scratch.h"
#include "stability.h"

namespace sixmat {

std::string divergence_cause(World& world) {
  const StabilityPrediction s = predict_stability(world);
  std::string cause = stability_verdict(world, s);
  const int level = world.settings.method == Method::Implicit ? 0 : stability_level(world, s);
  if (level == 1) cause += "; a large excursion (stretch, deep contact) can carry it over the limit";
  if (level == 0) cause += "; not the linear instability of the bonds: deep contacts or a large R are likelier";
  return cause;
}

[[noreturn]] void fail_diverged(World& world, int particle, const std::string& what) {
  throw SimulationError("step " + std::to_string(world.step_count + 1) + ": " +
                        world.layout.describe(particle) + ": " + what + " (diverged); likely cause: " +
                        divergence_cause(world));
}

void check_runaway_stretch(World& world) {
  const BondRows& bonds = world.bonds;
  const State& st = world.state;
  const int n = st.moving;
  const double factor = world.settings.runaway_stretch;
  if (bonds.pairs() == 0 || !(factor > 0.0)) return;
  MethodScratch& s = method_scratch(world);
  if (s.stretch_limit_sq.size() != bonds.pairs() || s.stretch_factor != factor) {
    s.stretch_limit_sq.resize(bonds.pairs());
    s.stretch_factor = factor;
    for (std::size_t k = 0; k < bonds.pairs(); ++k) {
      const double lim = factor * (std::sqrt(bonds.pair_rest_sq[k]) + 1.0);
      s.stretch_limit_sq[k] = lim * lim;
    }
  }
  // Each part of the pool finds its lowest failing row; the lowest of them
  // is reported, whatever the thread count.
  std::atomic<int> lowest{n};
  world.pool().parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end && i < lowest.load(std::memory_order_relaxed); ++i) {
      for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
        const int j = static_cast<int>(bonds.pair_j[k]);
        const double dx = st.p(0, j) - st.p(0, i), dy = st.p(1, j) - st.p(1, i), dz = st.p(2, j) - st.p(2, i);
        if (dx * dx + dy * dy + dz * dz > s.stretch_limit_sq[k]) {
          int cur = lowest.load();
          while (i < cur && !lowest.compare_exchange_weak(cur, i)) {
          }
          return;
        }
      }
    }
  }, 4096);
  const int i = lowest.load();
  if (i >= n) return;
  for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
    const int j = static_cast<int>(bonds.pair_j[k]);
    const double len = (st.p.col(j) - st.p.col(i)).norm();
    if (len * len <= s.stretch_limit_sq[k]) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf, "its bond to particle %d is %.4g long (rest length %.4g): runaway stretch",
                  j - world.layout.entity_of(i).block.first, len, std::sqrt(bonds.pair_rest_sq[k]));
    // Reported as found after the step that made it.
    --world.step_count;
    try {
      fail_diverged(world, i, buf);
    } catch (...) {
      ++world.step_count;
      throw;
    }
  }
}

double largest_bond_stretch(const World& world) {
  const BondRows& bonds = world.bonds;
  const State& st = world.state;
  double worst = 0.0;
  for (int i = 0; i < st.moving; ++i) {
    for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
      const double len = (st.p.col(bonds.pair_j[k]) - st.p.col(i)).norm();
      worst = std::max(worst, std::abs(len - std::sqrt(bonds.pair_rest_sq[k])));
    }
  }
  return worst;
}

}  // namespace sixmat
