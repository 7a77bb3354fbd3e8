#include "bond_lanes.h"

#include <algorithm>
#include <stdexcept>

#if defined(__x86_64__) || defined(__i386__)
#define SIXMAT_LANES_X86 1
#endif

namespace sixmat {

namespace {

constexpr int kLanes = BondLanes::kLanes;

// Whether entities a and b have the same rows of b: the same count of rows,
// entries and partners relative to their blocks.
bool alike(Block a, Block b, const std::vector<std::uint32_t>& row_start, const std::vector<std::uint32_t>& col) {
  if (a.count != b.count || a.count == 0) return false;
  const std::uint32_t a0 = row_start[a.first], b0 = row_start[b.first];
  if (row_start[a.first + a.count] - a0 != row_start[b.first + b.count] - b0) return false;
  for (int l = 1; l <= a.count; ++l) {
    if (row_start[a.first + l] - a0 != row_start[b.first + l] - b0) return false;
  }
  const std::uint32_t entries = row_start[a.first + a.count] - a0;
  for (std::uint32_t k = 0; k < entries; ++k) {
    if (col[a0 + k] - static_cast<std::uint32_t>(a.first) != col[b0 + k] - static_cast<std::uint32_t>(b.first)) {
      return false;
    }
  }
  return true;
}

// A group's coordinates lane by lane (x[kLanes l + r]: local particle l of
// lane r) and its sums, the same layout.
struct LaneArrays {
  const double *x, *y, *z;
  double *bx, *by, *bz;
};

// The kernel, written once on vectors of the kLanes lanes (GCC's vector
// extensions) and compiled for each instruction set below: one 512-bit
// register with AVX-512, two halves with AVX2, four SSE2 pairs elsewhere. The
// same operations in the same order on each lane, so the same bits:
// v = p_j - p_i; r2 = v.x^2 + v.y^2 + v.z^2; f = 0 if r2 == 0 else 1 - L0^2 / r2;
// the row's sum += v f, entry by entry in ascending j.
//
// Lanes at any double's alignment, read and written in place (no function
// passes a vector by value: its ABI differs between the instruction sets).
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double)), aligned(alignof(double)), may_alias));
#define SIXMAT_LANES_AT(p) (*reinterpret_cast<const Lanes*>(p))
#define SIXMAT_LANES_TO(p) (*reinterpret_cast<Lanes*>(p))

__attribute__((always_inline)) inline void lanes_kernel(const BondLanes& lanes, const BondLanes::Group& g,
                                                        const LaneArrays& a) {
  const std::uint32_t* start = lanes.local_start.data() + g.row_offset;
  const Lanes zero = {}, one = zero + 1.0;
  for (int l = 0; l < g.rows; ++l) {
    const std::size_t i = kLanes * static_cast<std::size_t>(l);
    const Lanes xi = SIXMAT_LANES_AT(a.x + i), yi = SIXMAT_LANES_AT(a.y + i), zi = SIXMAT_LANES_AT(a.z + i);
    Lanes sx = zero, sy = zero, sz = zero;
    for (std::uint32_t k = start[l]; k < start[l + 1]; ++k) {
      const std::size_t j = kLanes * static_cast<std::size_t>(lanes.local_col[k]);
      const Lanes dx = SIXMAT_LANES_AT(a.x + j) - xi, dy = SIXMAT_LANES_AT(a.y + j) - yi,
                  dz = SIXMAT_LANES_AT(a.z + j) - zi;
      const Lanes r2 = dx * dx + dy * dy + dz * dz;
      const Lanes q = SIXMAT_LANES_AT(lanes.rest.data() + kLanes * static_cast<std::size_t>(k)) / r2;
      // Divided in every lane (the select discards a coincident pair's 0/0).
      const Lanes f = r2 == zero ? zero : one - q;
      sx += dx * f;
      sy += dy * f;
      sz += dz * f;
    }
    SIXMAT_LANES_TO(a.bx + i) = sx;
    SIXMAT_LANES_TO(a.by + i) = sy;
    SIXMAT_LANES_TO(a.bz + i) = sz;
  }
}

void lanes_portable(const BondLanes& lanes, const BondLanes::Group& g, const LaneArrays& a) {
  lanes_kernel(lanes, g, a);
}
#ifdef SIXMAT_LANES_X86
__attribute__((target("avx2"))) void lanes_avx2(const BondLanes& lanes, const BondLanes::Group& g,
                                                const LaneArrays& a) {
  lanes_kernel(lanes, g, a);
}
__attribute__((target("avx512f"))) void lanes_avx512(const BondLanes& lanes, const BondLanes::Group& g,
                                                     const LaneArrays& a) {
  lanes_kernel(lanes, g, a);
}
#endif

}  // namespace

void BondLanes::clear() {
  groups.clear();
  group_of.clear();
  local_start.clear();
  local_col.clear();
  rest.clear();
}

void BondLanes::build(const BlockLayout& layout, const std::vector<std::uint32_t>& row_start,
                      const std::vector<std::uint32_t>& col, const std::vector<double>& rest_sq) {
  clear();
  const int entities = static_cast<int>(layout.entities.size());
  group_of.assign(static_cast<std::size_t>(entities), -1);
  for (int e = 0; e < entities;) {
    const Block first = layout.entities[e].block;
    int n = 1;
    while (e + n < entities && n < kLanes && alike(first, layout.entities[e + n].block, row_start, col)) ++n;
    if (n < 2) {
      ++e;
      continue;
    }
    const int index = static_cast<int>(groups.size());
    groups.push_back({e, n, first.count, static_cast<std::uint32_t>(local_start.size())});
    const std::uint32_t e0 = row_start[first.first], base = static_cast<std::uint32_t>(local_col.size());
    for (int l = 0; l <= first.count; ++l) local_start.push_back(base + row_start[first.first + l] - e0);
    const std::uint32_t entries = row_start[first.first + first.count] - e0;
    if (local_col.size() + entries > UINT32_MAX) throw std::length_error("too many bonds for 32-bit offsets");
    for (std::uint32_t k = 0; k < entries; ++k) local_col.push_back(col[e0 + k] - static_cast<std::uint32_t>(first.first));
    for (std::uint32_t k = 0; k < entries; ++k) {
      // Lanes past the group's copies repeat lane 0 (they are computed, never stored).
      for (int r = 0; r < kLanes; ++r) {
        rest.push_back(rest_sq[row_start[layout.entities[e + (r < n ? r : 0)].block.first] + k]);
      }
    }
    for (int r = 0; r < n; ++r) group_of[e + r] = index;
    e += n;
  }
}

std::size_t BondLanes::bytes() const {
  return groups.capacity() * sizeof(Group) + group_of.capacity() * sizeof(int) +
         (local_start.capacity() + local_col.capacity()) * sizeof(std::uint32_t) + rest.capacity() * sizeof(double);
}

bool lane_kernel_runs_here(LaneKernel k) {
  switch (k) {
    case LaneKernel::Portable:
      return true;
#ifdef SIXMAT_LANES_X86
    case LaneKernel::Avx2:
      return __builtin_cpu_supports("avx2");
    case LaneKernel::Avx512:
      return __builtin_cpu_supports("avx512f");
#else
    default:
      return false;
#endif
  }
  return false;
}

LaneKernel best_lane_kernel() {
  static const LaneKernel best = lane_kernel_runs_here(LaneKernel::Avx512) ? LaneKernel::Avx512
                                 : lane_kernel_runs_here(LaneKernel::Avx2) ? LaneKernel::Avx2
                                                                            : LaneKernel::Portable;
  return best;
}

void compute_lane_group(const BondLanes& lanes, const BlockLayout& layout, int g, int e0, int e1,
                        const double* p, double* bond, LaneKernel kernel) {
  const BondLanes::Group& group = lanes.groups[g];
  const int lane0 = std::max(e0, group.first_entity) - group.first_entity;
  const int lane1 = std::min(e1, group.first_entity + group.lanes) - group.first_entity;
  if (lane0 >= lane1) return;
  if (!lane_kernel_runs_here(kernel)) throw std::invalid_argument("lane kernel not supported by this CPU");
  // The thread's scratch, grown to the largest group it has run.
  thread_local std::vector<double> scratch;
  const std::size_t n = static_cast<std::size_t>(kLanes) * group.rows;
  if (scratch.size() < 6 * n) scratch.resize(6 * n);
  double* x = scratch.data();
  const LaneArrays a{x, x + n, x + 2 * n, x + 3 * n, x + 4 * n, x + 5 * n};
  // Lanes outside [lane0, lane1) compute a copy of lane0 (finite where it is).
  int first_row[kLanes];
  for (int r = 0; r < kLanes; ++r) {
    const int lane = lane0 <= r && r < lane1 ? r : lane0;
    first_row[r] = layout.entities[group.first_entity + lane].block.first;
  }
  for (int l = 0; l < group.rows; ++l) {
    for (int r = 0; r < kLanes; ++r) {
      const double* q = p + 3 * static_cast<std::size_t>(first_row[r] + l);
      x[kLanes * l + r] = q[0];
      x[n + kLanes * l + r] = q[1];
      x[2 * n + kLanes * l + r] = q[2];
    }
  }
  switch (kernel) {
#ifdef SIXMAT_LANES_X86
    case LaneKernel::Avx512:
      lanes_avx512(lanes, group, a);
      break;
    case LaneKernel::Avx2:
      lanes_avx2(lanes, group, a);
      break;
#endif
    default:
      lanes_portable(lanes, group, a);
  }
  for (int r = lane0; r < lane1; ++r) {
    for (int l = 0; l < group.rows; ++l) {
      double* out = bond + 3 * static_cast<std::size_t>(first_row[r] + l);
      out[0] = a.bx[kLanes * l + r];
      out[1] = a.by[kLanes * l + r];
      out[2] = a.bz[kLanes * l + r];
    }
  }
}

}  // namespace sixmat
