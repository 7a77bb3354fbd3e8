#include "bonds/bond_lanes.h"

#include <algorithm>
#include <cstring>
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

// Coordinates lane by lane and the sums, the same layout: for a group,
// x[kLanes l + r] is local particle l of lane r; for row strips, x[l] is the
// entity's local particle l (so a strip's kLanes rows are one vector).
struct LaneArrays {
  const double *x, *y, *z;
  double *bx, *by, *bz;
};

// The kernels, written once on GCC's vector extensions and compiled for each
// instruction set below on vectors of W of the kLanes lanes: W = 8 (one
// 512-bit register) with AVX-512, 4 with AVX2, 2 with SSE2. Pass c runs
// lanes [c, c + W) (no vector is wider than the target's registers: GCC
// splits a wider comparison lane by lane into branches). The same
// operations in the same order on each lane, so the same bits:
// v = p_j - p_i; r2 = v.x^2 + v.y^2 + v.z^2; f = 0 if r2 == 0 else 1 - L0^2 / r2;
// the row's sum += v f, entry by entry in ascending j.
//
// Vectors are read and written with memcpy (any double's alignment; a
// vector type's lowered alignment does not survive a template), and no
// function passes one by value: its ABI differs between the instruction sets.
template <int W>
struct Vec {
  typedef double V __attribute__((vector_size(W * sizeof(double))));
  // A comparison's lanes: all bits set where true. Selects are bit masks.
  typedef std::int64_t Mask __attribute__((vector_size(W * sizeof(double))));
};

template <class V>
__attribute__((always_inline)) inline void load(V& v, const double* p) {
  std::memcpy(&v, p, sizeof v);
}
template <class V>
__attribute__((always_inline)) inline void store(double* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}
// v where mask m is set, else +0 (a macro: no vector is returned by value).
#define SIXMAT_LANES_WHERE(T, m, v) (reinterpret_cast<typename T::V>(reinterpret_cast<typename T::Mask>(v) & (m)))

// One entry in W lanes, term as above (divided in every lane: the mask
// discards a coincident pair's 0/0 for +0). kMasked: lanes with L0^2 < 0
// (not bonded) add +0.
template <int W, bool kMasked, class V = typename Vec<W>::V>
__attribute__((always_inline)) inline void add_entry(const V& xj, const V& yj, const V& zj, const V& xi,
                                                     const V& yi, const V& zi, const V& rest, V& sx, V& sy,
                                                     V& sz) {
  using T = Vec<W>;
  const V zero = {}, one = zero + 1.0;
  const V dx = xj - xi, dy = yj - yi, dz = zj - zi;
  const V r2 = dx * dx + dy * dy + dz * dz;
  const V q = rest / r2;
  const V f = SIXMAT_LANES_WHERE(T, r2 != zero, one - q);
  if constexpr (kMasked) {
    const typename T::Mask bonded = rest >= zero;
    sx += SIXMAT_LANES_WHERE(T, bonded, dx * f);
    sy += SIXMAT_LANES_WHERE(T, bonded, dy * f);
    sz += SIXMAT_LANES_WHERE(T, bonded, dz * f);
  } else {
    sx += dx * f;
    sy += dy * f;
    sz += dz * f;
  }
}

// The W lanes at offset i of x, y, z.
template <class V>
__attribute__((always_inline)) inline void load3(V& x, V& y, V& z, const LaneArrays& a, std::size_t i) {
  load(x, a.x + i);
  load(y, a.y + i);
  load(z, a.z + i);
}

// A group, lanes [c, c + W): lane r is copy r; partners are vector loads.
template <int W>
__attribute__((always_inline)) inline void group_kernel(const BondLanes& lanes, const BondLanes::Group& g,
                                                        const LaneArrays& a, int c) {
  using V = typename Vec<W>::V;
  const std::uint32_t* start = lanes.local_start.data() + g.row_offset;
  for (int l = 0; l < g.rows; ++l) {
    const std::size_t i = kLanes * static_cast<std::size_t>(l) + c;
    V xi, yi, zi, sx = {}, sy = {}, sz = {};
    load3(xi, yi, zi, a, i);
    for (std::uint32_t k = start[l]; k < start[l + 1]; ++k) {
      V xj, yj, zj, rest;
      load3(xj, yj, zj, a, kLanes * static_cast<std::size_t>(lanes.local_col[k]) + c);
      load(rest, lanes.rest.data() + kLanes * static_cast<std::size_t>(k) + c);
      add_entry<W, false>(xj, yj, zj, xi, yi, zi, rest, sx, sy, sz);
    }
    store(a.bx + i, sx);
    store(a.by + i, sy);
    store(a.bz + i, sz);
  }
}

// Row strips b0..b1 of one entity, lanes [c, c + W): lane r is row r of the
// strip; partners are broadcasts.
template <int W>
__attribute__((always_inline)) inline void rows_kernel(const BondLanes& lanes, std::uint32_t b0, std::uint32_t b1,
                                                       const LaneArrays& a, int c) {
  using V = typename Vec<W>::V;
  const V zero = {};
  for (std::uint32_t b = b0; b < b1; ++b) {
    const BondLanes::RowStrip& strip = lanes.row_strips[b];
    const std::size_t i = kLanes * static_cast<std::size_t>(b - b0) + c;
    V xi, yi, zi, sx = {}, sy = {}, sz = {};
    load3(xi, yi, zi, a, i);
    for (std::uint32_t k = strip.col_begin; k < strip.col_end; ++k) {
      const std::uint32_t j = lanes.strip_col[k];
      const V xj = zero + a.x[j], yj = zero + a.y[j], zj = zero + a.z[j];
      V rest;
      load(rest, lanes.strip_rest.data() + kLanes * static_cast<std::size_t>(k) + c);
      add_entry<W, true>(xj, yj, zj, xi, yi, zi, rest, sx, sy, sz);
    }
    store(a.bx + i, sx);
    store(a.by + i, sy);
    store(a.bz + i, sz);
  }
}

// What one call computes: a group, or an entity's row strips [b0, b1).
struct LaneJob {
  const BondLanes* lanes;
  const BondLanes::Group* group;  // null: row strips
  std::uint32_t b0, b1;
  LaneArrays a;
};

template <int W>
__attribute__((always_inline)) inline void run_job(const LaneJob& job) {
  for (int c = 0; c < kLanes; c += W) {
    if (job.group) {
      group_kernel<W>(*job.lanes, *job.group, job.a, c);
    } else {
      rows_kernel<W>(*job.lanes, job.b0, job.b1, job.a, c);
    }
  }
}

void job_portable(const LaneJob& job) { run_job<2>(job); }
#ifdef SIXMAT_LANES_X86
__attribute__((target("avx2"))) void job_avx2(const LaneJob& job) { run_job<4>(job); }
__attribute__((target("avx512f"))) void job_avx512(const LaneJob& job) { run_job<8>(job); }
#endif

void run_job_on(Simd simd, const LaneJob& job) {
  if (!simd_runs_here(simd)) throw std::invalid_argument("lane kernel not supported by this CPU");
  switch (simd) {
#ifdef SIXMAT_LANES_X86
    case Simd::Avx512:
      job_avx512(job);
      break;
    case Simd::Avx2:
      job_avx2(job);
      break;
#endif
    default:
      job_portable(job);
  }
}

// The calling thread's scratch for the 6 arrays of n doubles of LaneArrays
// (grown to the largest it has needed): x, y, z first.
double* thread_scratch(std::size_t n) {
  thread_local std::vector<double> scratch;
  if (scratch.size() < 6 * n) scratch.resize(6 * n);
  return scratch.data();
}

LaneArrays arrays_in(double* x, std::size_t n) { return {x, x + n, x + 2 * n, x + 3 * n, x + 4 * n, x + 5 * n}; }

// The rows of an entity outside the groups into row strips, if they fill
// enough lanes (BondLanes::kMinBusyLanes).
void add_row_strips(BondLanes& lanes, Block block, const std::vector<std::uint32_t>& row_start,
                    const std::vector<std::uint32_t>& col, const std::vector<double>& rest_sq) {
  const std::uint32_t first = static_cast<std::uint32_t>(block.first);
  std::vector<BondLanes::RowStrip> strips;
  std::vector<std::uint32_t> cols;
  for (int l0 = 0; l0 < block.count; l0 += kLanes) {
    const int rows = std::min(kLanes, block.count - l0);
    const std::uint32_t begin = static_cast<std::uint32_t>(cols.size());
    for (int r = 0; r < rows; ++r) {
      for (std::uint32_t k = row_start[first + l0 + r]; k < row_start[first + l0 + r + 1]; ++k) {
        cols.push_back(col[k] - first);
      }
    }
    std::sort(cols.begin() + begin, cols.end());
    cols.erase(std::unique(cols.begin() + begin, cols.end()), cols.end());
    strips.push_back({block.first + l0, rows, begin, static_cast<std::uint32_t>(cols.size())});
  }
  const std::uint32_t entries = row_start[first + block.count] - row_start[first];
  // Strips that would leave most lanes idle are not kept: decided before
  // their rest lengths are laid out (kLanes doubles per partner).
  if (entries == 0 || entries < static_cast<std::size_t>(BondLanes::kMinBusyLanes) * cols.size()) return;
  std::vector<double> rests(kLanes * cols.size(), -1.0);
  for (const BondLanes::RowStrip& b : strips) {
    const int l0 = b.first_row - block.first;
    for (int r = 0; r < b.rows; ++r) {
      // Both ascending: walk the row's entries along the strip's partners.
      std::uint32_t c = b.col_begin;
      for (std::uint32_t k = row_start[first + l0 + r]; k < row_start[first + l0 + r + 1]; ++k) {
        while (cols[c] != col[k] - first) ++c;
        rests[kLanes * c + r] = rest_sq[k];
      }
    }
  }
  const std::uint32_t base = static_cast<std::uint32_t>(lanes.strip_col.size());
  if (base + cols.size() > UINT32_MAX) throw std::length_error("too many bonds for 32-bit offsets");
  for (BondLanes::RowStrip& b : strips) {
    b.col_begin += base;
    b.col_end += base;
    lanes.row_strips.push_back(b);
  }
  lanes.strip_col.insert(lanes.strip_col.end(), cols.begin(), cols.end());
  lanes.strip_rest.insert(lanes.strip_rest.end(), rests.begin(), rests.end());
}

}  // namespace

void BondLanes::clear() {
  groups.clear();
  group_of.clear();
  local_start.clear();
  local_col.clear();
  rest.clear();
  row_strips.clear();
  entity_strips.clear();
  strip_col.clear();
  strip_rest.clear();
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
  entity_strips.assign(1, 0);
  for (int e = 0; e < entities; ++e) {
    if (group_of[e] < 0) add_row_strips(*this, layout.entities[e].block, row_start, col, rest_sq);
    entity_strips.push_back(static_cast<std::uint32_t>(row_strips.size()));
  }
}

bool BondLanes::covers_every_entity() const {
  for (std::size_t e = 0; e < group_of.size(); ++e) {
    if (group_of[e] < 0 && !has_row_strips(static_cast<int>(e))) return false;
  }
  return true;
}

std::size_t BondLanes::bytes() const {
  return groups.capacity() * sizeof(Group) + group_of.capacity() * sizeof(int) +
         (local_start.capacity() + local_col.capacity() + entity_strips.capacity() + strip_col.capacity()) *
             sizeof(std::uint32_t) +
         (rest.capacity() + strip_rest.capacity()) * sizeof(double) + row_strips.capacity() * sizeof(RowStrip);
}

void compute_lane_group(const BondLanes& lanes, const BlockLayout& layout, int g, int e0, int e1,
                        const double* p, double* bond, Simd simd) {
  const BondLanes::Group& group = lanes.groups[g];
  const int lane0 = std::max(e0, group.first_entity) - group.first_entity;
  const int lane1 = std::min(e1, group.first_entity + group.lanes) - group.first_entity;
  if (lane0 >= lane1) return;
  const std::size_t n = static_cast<std::size_t>(kLanes) * group.rows;
  double* x = thread_scratch(n);
  const LaneArrays a = arrays_in(x, n);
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
  run_job_on(simd, {&lanes, &group, 0, 0, a});
  for (int r = lane0; r < lane1; ++r) {
    for (int l = 0; l < group.rows; ++l) {
      double* out = bond + 3 * static_cast<std::size_t>(first_row[r] + l);
      out[0] = a.bx[kLanes * l + r];
      out[1] = a.by[kLanes * l + r];
      out[2] = a.bz[kLanes * l + r];
    }
  }
}

void compute_row_strips(const BondLanes& lanes, const BlockLayout& layout, int e, const double* p, double* bond,
                        Simd simd) {
  const std::uint32_t b0 = lanes.entity_strips[e], b1 = lanes.entity_strips[e + 1];
  if (b0 == b1) return;
  const Block block = layout.entities[e].block;
  const std::size_t n = static_cast<std::size_t>(kLanes) * (b1 - b0);
  double* x = thread_scratch(n);
  const LaneArrays a = arrays_in(x, n);
  for (int l = 0; l < block.count; ++l) {
    const double* q = p + 3 * static_cast<std::size_t>(block.first + l);
    x[l] = q[0];
    x[n + l] = q[1];
    x[2 * n + l] = q[2];
  }
  // The last strip's lanes past the entity: bonded to nothing, any finite value.
  for (std::size_t l = static_cast<std::size_t>(block.count); l < n; ++l) x[l] = x[n + l] = x[2 * n + l] = 0.0;
  run_job_on(simd, {&lanes, nullptr, b0, b1, a});
  for (int l = 0; l < block.count; ++l) {
    double* out = bond + 3 * static_cast<std::size_t>(block.first + l);
    out[0] = a.bx[l];
    out[1] = a.by[l];
    out[2] = a.bz[l];
  }
}

}  // namespace sixmat
