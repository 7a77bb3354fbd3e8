#include "faults/divergence.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/non_finite.h"
#include "faults/step_words.h"

namespace sixmat {

std::string divergence_cause(World& world, int e) {
  if (world.explain_divergence) return world.explain_divergence(world, e);
  return "a time step above the stability limit, deep contacts or a large R";
}

void fail_non_finite_motion(World& world, const Eigen::Ref<const Eigen::Matrix3Xd>& v,
                            const Eigen::Ref<const Eigen::Matrix3Xd>& p) {
  const int n = world.state.moving;
  const int iv = first_non_finite(v, 0, n), ip = first_non_finite(p, 0, n);
  if (iv == n && ip == n) return;
  if (iv <= ip) fail_diverged(world, iv, "velocity is not finite");
  fail_diverged(world, ip, "position is not finite");
}

[[noreturn]] void fail_diverged(World& world, int particle, const std::string& what) {
  const EntitySlot& slot = world.layout.entity_of(particle);
  throw SimulationError(during_step(world.step_count) + ": " +
                            world.layout.describe(particle) + ": " + what + " (diverged); likely cause: " +
                            divergence_cause(world, world.layout.owner[particle]),
                        world.step_count + 1, slot.name, particle - slot.block.first);
}

const std::vector<double>* runaway_limits(World& world) {
  const BondRows& bonds = world.bonds;
  const double factor = world.settings.runaway_stretch;
  if (bonds.pairs() == 0 || !(factor > 0.0)) return nullptr;
  RunawayLimits& r = world.runaway_limits;
  if (r.limit_sq.size() != bonds.pairs() || r.factor != factor) {
    r.limit_sq.resize(bonds.pairs());
    r.factor = factor;
    for (std::size_t k = 0; k < bonds.pairs(); ++k) {
      const double lim = factor * (std::sqrt(bonds.pair_rest_sq[k]) + 1.0);
      r.limit_sq[k] = lim * lim;
    }
  }
  return &r.limit_sq;
}

int first_runaway_row(const World& world, const Eigen::Ref<const Eigen::Matrix3Xd>& p, const std::vector<double>& limit_sq,
                      int begin, int end) {
  const BondRows& bonds = world.bonds;
  for (int i = begin; i < end; ++i) {
    for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
      const int j = static_cast<int>(bonds.pair_j[k]);
      const double dx = p(0, j) - p(0, i), dy = p(1, j) - p(1, i), dz = p(2, j) - p(2, i);
      if (dx * dx + dy * dy + dz * dz > limit_sq[k]) return i;
    }
  }
  return end;
}

void fail_runaway(World& world, int i) {
  const BondRows& bonds = world.bonds;
  const State& st = world.state;
  const std::vector<double>& limit_sq = *runaway_limits(world);
  std::string what = "a runaway bond";
  for (std::uint32_t k = bonds.row_pairs[i]; k < bonds.row_pairs[i + 1]; ++k) {
    const int j = static_cast<int>(bonds.pair_j[k]);
    // The test of first_runaway_row, term for term.
    const double dx = st.p(0, j) - st.p(0, i), dy = st.p(1, j) - st.p(1, i), dz = st.p(2, j) - st.p(2, i);
    if (!(dx * dx + dy * dy + dz * dz > limit_sq[k])) continue;
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    char buf[256];
    std::snprintf(buf, sizeof buf, "its bond to particle %d is %.4g long (rest length %.4g): runaway stretch",
                  j - world.layout.entity_of(i).block.first, len, std::sqrt(bonds.pair_rest_sq[k]));
    what = buf;
    break;
  }
  // Reported as found after the step that made it.
  --world.step_count;
  try {
    fail_diverged(world, i, what);
  } catch (...) {
    ++world.step_count;
    throw;
  }
}

void check_runaway_stretch(World& world) {
  const std::vector<double>* limits = runaway_limits(world);
  if (!limits) return;
  // Each part finds its lowest failing row; the lowest of them is reported,
  // whatever the thread count.
  const int n = world.state.moving;
  const int parts = std::clamp(n / 1024, 1, world.pool().size());
  std::vector<int> lowest(static_cast<std::size_t>(parts), n);
  world.pool().parallel_for(parts, [&](int b, int e) {
    for (int k = b; k < e; ++k) {
      const int first = static_cast<int>(static_cast<long long>(n) * k / parts);
      const int last = static_cast<int>(static_cast<long long>(n) * (k + 1) / parts);
      const int i = first_runaway_row(world, world.state.p, *limits, first, last);
      lowest[k] = i < last ? i : n;
    }
  }, 1);
  const int i = *std::min_element(lowest.begin(), lowest.end());
  if (i < n) fail_runaway(world, i);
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
