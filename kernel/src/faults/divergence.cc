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

namespace {

// The runaway test of one row's pairs k0..k1, from coordinates as separate
// arrays (x[j - lo] is particle j's): whether any pair is longer than its
// limit. Without a branch per pair (a runaway is the rare case), and with
// contiguous loads where the partners are j0, j0 + 1, ..., which vectorise.
struct RunawayRow {
  const double *x, *y, *z, *limit;
  const std::uint32_t* pair_j;
  int lo;
  double xi, yi, zi;
  std::uint32_t k0, k1;
  bool contiguous;
};

__attribute__((always_inline)) inline bool runaway_in_row(const RunawayRow& r) {
  std::uint64_t over = 0;
  if (r.contiguous) {
    const std::size_t j0 = r.pair_j[r.k0] - static_cast<std::size_t>(r.lo);
    const double* __restrict x = r.x + j0;
    const double* __restrict y = r.y + j0;
    const double* __restrict z = r.z + j0;
    const double* __restrict limit = r.limit + r.k0;
    const std::uint32_t n = r.k1 - r.k0;
    for (std::uint32_t k = 0; k < n; ++k) {
      const double dx = x[k] - r.xi, dy = y[k] - r.yi, dz = z[k] - r.zi;
      over |= static_cast<std::uint64_t>(dx * dx + dy * dy + dz * dz > limit[k]);
    }
    return over != 0;
  }
  for (std::uint32_t k = r.k0; k < r.k1; ++k) {
    const std::size_t j = r.pair_j[k] - static_cast<std::size_t>(r.lo);
    const double dx = r.x[j] - r.xi, dy = r.y[j] - r.yi, dz = r.z[j] - r.zi;
    over |= static_cast<std::uint64_t>(dx * dx + dy * dy + dz * dz > r.limit[k]);
  }
  return over != 0;
}

bool runaway_baseline(const RunawayRow& r) { return runaway_in_row(r); }
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2"))) bool runaway_avx2(const RunawayRow& r) { return runaway_in_row(r); }
__attribute__((target("avx512f"))) bool runaway_avx512(const RunawayRow& r) { return runaway_in_row(r); }
#endif

bool runaway_in(Simd simd, const RunawayRow& r) {
  switch (simd) {
#if defined(__GNUC__) && defined(__x86_64__)
    case Simd::Avx512:
      return runaway_avx512(r);
    case Simd::Avx2:
      return runaway_avx2(r);
#endif
    default:
      return runaway_baseline(r);
  }
}

}  // namespace

int first_runaway_row(const World& world, const Eigen::Ref<const Eigen::Matrix3Xd>& p, const std::vector<double>& limit_sq,
                      int begin, int end) {
  const BondRows& bonds = world.bonds;
  const std::uint32_t* row_pairs = bonds.row_pairs.data();
  const std::uint32_t* pair_j = bonds.pair_j.data();
  // The particles the rows' pairs reach (partners ascending within a row).
  int lo = begin, hi = end;
  for (int i = begin; i < end; ++i) {
    if (row_pairs[i] == row_pairs[i + 1]) continue;
    lo = std::min(lo, static_cast<int>(pair_j[row_pairs[i]]));
    hi = std::max(hi, static_cast<int>(pair_j[row_pairs[i + 1] - 1]) + 1);
  }
  if (lo >= hi) return end;
  // Their coordinates as separate arrays (the calling thread's scratch).
  thread_local std::vector<double> scratch;
  const std::size_t n = static_cast<std::size_t>(hi - lo);
  if (scratch.size() < 3 * n) scratch.resize(3 * n);
  double *x = scratch.data(), *y = x + n, *z = y + n;
  for (std::size_t l = 0; l < n; ++l) {
    const int j = lo + static_cast<int>(l);
    x[l] = p(0, j);
    y[l] = p(1, j);
    z[l] = p(2, j);
  }
  for (int i = begin; i < end; ++i) {
    if (row_pairs[i] == row_pairs[i + 1]) continue;
    const std::size_t l = static_cast<std::size_t>(i - lo);
    const RunawayRow row{x, y, z, limit_sq.data(), pair_j, lo, x[l], y[l], z[l], row_pairs[i], row_pairs[i + 1],
                         bonds.row_contiguous[i] != 0};
    if (runaway_in(world.simd, row)) return i;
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
