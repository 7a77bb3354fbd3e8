#include "step/paper_step.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "faults/divergence.h"
#include "faults/entity_faults.h"
#include "step/pieces.h"

namespace sixmat {

namespace {

template <class Columns>
MutableColumns own_columns(Columns& m, Block b) {
  return MutableColumns(m.data() + 3 * static_cast<std::ptrdiff_t>(b.first), 3, b.count);
}

// Whether this step's phases are timed (see kProfileEvery).
bool timed_step(const World& world) { return world.step_count % kProfileEvery == 0; }
constexpr double kProfileWeight = static_cast<double>(kProfileEvery);

// Runs hook(e) for every entity on the pool (entity_faults.h), then raises
// the lowest entity's fault.
template <class Hook>
void for_each_entity(World& world, const char* hook_name, const Eigen::Ref<const Eigen::Matrix3Xd>& out,
                     const char* value, Hook&& hook) {
  const int entities = static_cast<int>(world.layout.entities.size());
  EntityFaults faults(entities);
  world.pool().parallel_for(entities, [&](int begin, int end) {
    faults.run(world.layout, begin, end, out, hook);
  }, 8);
  faults.raise(world, hook_name, value);
}

constexpr const char* kReactValue = "R (from the plugin's React)";
constexpr const char* kRememberValue = "memory (from the plugin's Remember)";

}  // namespace

StepContext step_context(const World& world, int e) {
  return StepContext(world.state.view(), world.layout.entities[e].block, &world.grid,
                     world.step_count, world.settings.time_step, &world.moving_index);
}

// --- R: the entities' reactions, from the start-of-step state.
void react_entity(World& world, int e) {
  State& st = world.state;
  const EntitySlot& slot = world.layout.entities[e];
  MutableColumns r = own_columns(st.r, slot.block);
  r.setZero();
  slot.entity->react(step_context(world, e), r);
}

// --- The broad phase: the pairs within contact range (c's candidates).
void broad_phase(World& world) {
  PhaseTimer t(world.profile, Phase::BroadPhase, timed_step(world), kProfileWeight);
  world.contacts.update(world.state, world.collisions, world.grid, world.pool(), world.row_parts().row_begin);
}

// --- B: the bond terms of b's rows.
void bond_forces(World& world, int e0, int e1) {
  compute_entity_bonds(world.bonds, world.state, world.layout, e0, e1, world.state.bond, world.simd);
}

// --- C: the contact terms of the candidate pairs.
void contact_forces(World& world, int r0, int r1) {
  compute_contact_forces(world.contacts, world.state, r0, r1, world.state.contact);
}

// --- Integrate: v' = ((d v + B) + C) + R, p' = p + t v'.
namespace {

struct IntegrateJob {
  const double *d, *v, *bond, *contact, *r, *p;
  double *v_next, *p_next;
  double t;
  int begin, end;
};

// The exponent field of a double; adding its lowest bit carries into the
// sign bit exactly when the field is all ones (infinite or NaN), so an OR of
// such sums over many values has its top bit set when one was not finite:
// an integer test the loops below can run in lanes.
constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
constexpr std::uint64_t kExponentLsb = 0x0010000000000000ULL;

__attribute__((always_inline)) inline std::uint64_t not_finite_top_bit(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & kExponent) + kExponentLsb;
}

// One row's three components in the formula's order (no fused multiply-add:
// -ffp-contract=off); returns the not-finite bits.
__attribute__((always_inline)) inline std::uint64_t integrate_row(const IntegrateJob& job, int i) {
  const double di = job.d[i];
  std::uint64_t bad = 0;
  for (int a = 0; a < 3; ++a) {
    const std::size_t k = 3 * static_cast<std::size_t>(i) + a;
    const double v = ((di * job.v[k] + job.bond[k]) + job.contact[k]) + job.r[k];
    const double p = job.p[k] + job.t * v;
    job.v_next[k] = v;
    job.p_next[k] = p;
    bad |= not_finite_top_bit(v) | not_finite_top_bit(p);
  }
  return bad;
}

// W rows at a time as 3 vectors of W doubles (the rows' 3 W components in
// memory order), each lane with the d of its component's row. The
// same operations on every component as integrate_row, so the same bits.
template <int W>
struct Lanes {
  typedef double V __attribute__((vector_size(W * sizeof(double))));
  typedef std::uint64_t U __attribute__((vector_size(W * sizeof(double))));
};

template <int W>
__attribute__((always_inline)) inline bool integrate_job(const IntegrateJob& job) {
  using V = typename Lanes<W>::V;
  using U = typename Lanes<W>::U;
  const V t = V{} + job.t;
  U bad = {};
  int i = job.begin;
  for (; i + W <= job.end; i += W) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c) * W;
      V v0, b, cc, r, p0;
      std::memcpy(&v0, job.v + k, sizeof v0);
      std::memcpy(&b, job.bond + k, sizeof b);
      std::memcpy(&cc, job.contact + k, sizeof cc);
      std::memcpy(&r, job.r + k, sizeof r);
      std::memcpy(&p0, job.p + k, sizeof p0);
      // Lane l holds component 3 i + c W + l, of row i + (c W + l) / 3.
      V dc;
      for (int l = 0; l < W; ++l) dc[l] = job.d[i + (c * W + l) / 3];
      const V v = ((dc * v0 + b) + cc) + r;
      const V p = p0 + t * v;
      std::memcpy(job.v_next + k, &v, sizeof v);
      std::memcpy(job.p_next + k, &p, sizeof p);
      const U ev = reinterpret_cast<U>(v) & kExponent, ep = reinterpret_cast<U>(p) & kExponent;
      bad |= (ev + kExponentLsb) | (ep + kExponentLsb);
    }
  }
  std::uint64_t any = 0;
  for (int l = 0; l < W; ++l) any |= bad[l];
  for (; i < job.end; ++i) any |= integrate_row(job, i);
  return (any >> 63) == 0;
}

bool integrate_baseline(const IntegrateJob& job) { return integrate_job<2>(job); }
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2"))) bool integrate_avx2(const IntegrateJob& job) { return integrate_job<4>(job); }
__attribute__((target("avx512f"))) bool integrate_avx512(const IntegrateJob& job) { return integrate_job<8>(job); }
#endif

}  // namespace

bool integrate_rows(State& st, double t, int begin, int end, Simd simd) {
  const IntegrateJob job{st.d.data(), st.v.data(), st.bond.data(), st.contact.data(), st.r.data(), st.p.data(),
                         st.v_next.data(), st.p_next.data(), t, begin, end};
  switch (simd) {
#if defined(__GNUC__) && defined(__x86_64__)
    case Simd::Avx512:
      return integrate_avx512(job);
    case Simd::Avx2:
      return integrate_avx2(job);
#endif
    default:
      return integrate_baseline(job);
  }
}

// --- M: the entities' memory, from the start-of-step state.
void remember_entity(World& world, int e) {
  State& st = world.state;
  const EntitySlot& slot = world.layout.entities[e];
  MutableColumns own = own_columns(st.m_next, slot.block);
  own = st.m.middleCols(slot.block.first, slot.block.count);
  slot.entity->remember(step_context(world, e), own);
}

void evaluate_reactions(World& world) {
  world.moving_index.begin_step(world.state, world.layout, world.collisions);
  for_each_entity(world, "React", world.state.r, kReactValue, [&](int e) { react_entity(world, e); });
}

void evaluate_forces(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
  broad_phase(world);
  {
    PhaseTimer t(world.profile, Phase::Bonds, timed, kProfileWeight);
    world.bonds.size_world_scratch();
    world.pool().parallel_for(st.moving, [&](int b, int e) { gather_bond_positions(world.bonds, st, b, e); }, 8192);
    world.pool().parallel_for(st.moving, [&](int b, int e) { compute_bond_terms(world.bonds, b, e, world.simd); }, 1024);
    world.pool().parallel_for(st.moving, [&](int b, int e) { compute_bond_forces(world.bonds, st, b, e, st.bond); }, 1024);
  }
  {
    PhaseTimer t(world.profile, Phase::Contacts, timed, kProfileWeight);
    world.pool().parallel_for(st.moving, [&](int b, int e) { contact_forces(world, b, e); }, 1024);
  }
}

void evaluate_memory(World& world) {
  // The methods' stages move p between React and Remember: index it afresh.
  world.moving_index.begin_step(world.state, world.layout, world.collisions);
  for_each_entity(world, "Remember", world.state.m_next, kRememberValue, [&](int e) { remember_entity(world, e); });
}

namespace {

// The phases one job each, rows cut evenly (when the parts of RowParts are
// not aligned: one entity holds most of the world).
void run_phases_whole(World& world, bool timed) {
  State& st = world.state;
  {
    PhaseTimer t(world.profile, Phase::React, timed, kProfileWeight);
    evaluate_reactions(world);
  }
  evaluate_forces(world);
  {
    PhaseTimer t(world.profile, Phase::Integrate, timed, kProfileWeight);
    // Rows in fixed parts; each part's flag is its own word (no sharing).
    constexpr int kRowsPerPart = 2048;
    const int parts = (st.moving + kRowsPerPart - 1) / kRowsPerPart;
    std::vector<std::uint8_t> part_finite(parts, 1);
    world.pool().parallel_for(parts, [&](int b, int e) {
      for (int k = b; k < e; ++k) {
        const int first = k * kRowsPerPart, last = std::min(st.moving, first + kRowsPerPart);
        part_finite[k] = integrate_rows(st, world.settings.time_step, first, last, world.simd);
      }
    }, 1);
    if (std::find(part_finite.begin(), part_finite.end(), 0) != part_finite.end()) {
      fail_non_finite_motion(world, st.v_next, st.p_next);
    }
  }
  {
    PhaseTimer t(world.profile, Phase::Remember, timed, kProfileWeight);
    evaluate_memory(world);
  }
}

// Every phase of each piece of the aligned parts in one job (step/pieces.h),
// with the runaway check of the new positions when `limits`, and the next
// broad phase's work on the piece's new positions (ContactCandidates::ahead).
// Faults are raised as the phases run one by one would: React's first, then
// a non-finite result, then Remember's. Returns the lowest row with a runaway
// bond (state.moving: none), for the caller to raise after the commit.
// What a step of the pieces keeps between steps, so that it allocates
// nothing: its lists are reset and refilled (one per thread that steps).
struct PieceScratch {
  EntityFaults react, remember;
  std::vector<Piece> pieces;
  std::vector<int> first_piece;
  std::vector<std::uint8_t> finite;  // a word per piece: no sharing
  std::vector<int> runaway;          // lowest runaway row per piece
};

PieceScratch& piece_scratch() {
  thread_local PieceScratch scratch;
  return scratch;
}

int run_phases_in_pieces(World& world, const RowParts& parts, bool timed, const std::vector<double>* limits) {
  State& st = world.state;
  const int entities = static_cast<int>(world.layout.entities.size());
  PieceScratch& s = piece_scratch();
  s.react.reset(entities);
  s.remember.reset(entities);
  cut_pieces(world.layout, parts, s.pieces, s.first_piece);
  s.finite.assign(s.pieces.size(), 1);
  s.runaway.assign(limits ? s.pieces.size() : 0, st.moving);
  ContactCandidates& contacts = world.contacts;
  world.moving_index.begin_step(st, world.layout, world.collisions);
  const bool ahead = contacts.wants_ahead();
  if (ahead) contacts.begin_ahead(static_cast<int>(s.pieces.size()));
  struct Step {
    World& world;
    State& st;
    PieceScratch& s;
    const std::vector<double>* limits;
    bool ahead;
  } step{world, st, s, limits, ahead};
  // One reference captured (kept inline by std::function, no allocation).
  run_pieces(world, parts, s.pieces, s.first_piece, timed, kProfileWeight, [&step](int k, const Piece& pc, PhaseLaps& laps) {
    World& world = step.world;
    State& st = step.st;
    step.s.react.run(world.layout, pc.e0, pc.e1, st.r, [&](int e) { react_entity(world, e); });
    laps.lap(Phase::React);
    bond_forces(world, pc.e0, pc.e1);
    laps.lap(Phase::Bonds);
    contact_forces(world, pc.r0, pc.r1);
    laps.lap(Phase::Contacts);
    step.s.finite[k] = integrate_rows(st, world.settings.time_step, pc.r0, pc.r1, world.simd);
    if (step.limits) {
      const int i = first_runaway_row(world, st.p_next, *step.limits, pc.r0, pc.r1);
      if (i < pc.r1) step.s.runaway[k] = i;
    }
    laps.lap(Phase::Integrate);
    step.s.remember.run(world.layout, pc.e0, pc.e1, st.m_next, [&](int e) { remember_entity(world, e); });
    laps.lap(Phase::Remember);
    if (step.ahead) world.contacts.ahead(st, st.p_next.data(), world.collisions, k, pc.r0, pc.r1);
    laps.lap(Phase::BroadPhase);
  });
  s.react.raise(world, "React", kReactValue);
  if (std::find(s.finite.begin(), s.finite.end(), 0) != s.finite.end()) {
    fail_non_finite_motion(world, st.v_next, st.p_next);
  }
  s.remember.raise(world, "Remember", kRememberValue);
  return s.runaway.empty() ? st.moving : *std::min_element(s.runaway.begin(), s.runaway.end());
}

}  // namespace

void paper_step(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
  const bool check_stretch = (world.step_count + 1) % kStretchCheckEvery == 0;
  const RowParts& parts = world.row_parts();
  int runaway = st.moving;  // lowest row with a runaway bond (pieces)
  if (parts.aligned) {
    broad_phase(world);  // C needs the candidates before the pieces start
    const std::vector<double>* limits = check_stretch ? runaway_limits(world) : nullptr;
    const bool ahead = world.contacts.wants_ahead();
    try {
      runaway = run_phases_in_pieces(world, parts, timed, limits);
    } catch (...) {
      // Rows rebuilt ahead may be of positions that are never committed.
      if (ahead) world.contacts.init(st, world.contacts.skin());
      throw;
    }
    st.commit();
    if (ahead) world.contacts.accept_ahead();
  } else {
    run_phases_whole(world, timed);
    st.commit();
  }
  ++world.step_count;
  ++world.profile.steps;
  ++world.profile.evaluations;
  world.profile.pair_evaluations += static_cast<std::int64_t>(world.bonds.entries() + world.contacts.entries());
  world.profile.contact_evaluations += static_cast<std::int64_t>(world.contacts.entries());
  if (runaway < st.moving) fail_runaway(world, runaway);
  if (check_stretch && !parts.aligned) check_runaway_stretch(world);
}

}  // namespace sixmat
