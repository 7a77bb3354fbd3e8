#include "step.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "divergence.h"
#include "entity_faults.h"
#include "fused_phases.h"
#include "integrator.h"

namespace sixmat {

StepContext step_context(const World& world, int e) {
  return StepContext(world.state.view(), world.layout.entities[e].block, &world.grid,
                     world.step_count, world.settings.time_step);
}

namespace {

template <class Columns>
MutableColumns own_columns(Columns& m, Block b) {
  return MutableColumns(m.data() + 3 * static_cast<std::ptrdiff_t>(b.first), 3, b.count);
}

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

// Whether this step's phases are timed (see kProfileEvery).
bool timed_step(const World& world) { return world.step_count % kProfileEvery == 0; }
constexpr double kProfileWeight = static_cast<double>(kProfileEvery);

}  // namespace

void react_entity(World& world, int e) {
  State& st = world.state;
  const EntitySlot& slot = world.layout.entities[e];
  MutableColumns r = own_columns(st.r, slot.block);
  r.setZero();
  slot.entity->react(step_context(world, e), r);
}

void remember_entity(World& world, int e) {
  State& st = world.state;
  const EntitySlot& slot = world.layout.entities[e];
  MutableColumns own = own_columns(st.m_next, slot.block);
  own = st.m.middleCols(slot.block.first, slot.block.count);
  slot.entity->remember(step_context(world, e), own);
}

void evaluate_reactions(World& world) {
  for_each_entity(world, "React", world.state.r, "R (from the plugin's React)",
                  [&](int e) { react_entity(world, e); });
}

void update_candidates(World& world) {
  PhaseTimer t(world.profile, Phase::BroadPhase, timed_step(world), kProfileWeight);
  world.contacts.update(world.state, world.collisions, world.grid, world.pool(), world.row_parts().row_begin);
}

void evaluate_forces(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
  update_candidates(world);
  {
    PhaseTimer t(world.profile, Phase::Bonds, timed, kProfileWeight);
    world.bonds.size_world_scratch();
    world.pool().parallel_for(st.moving, [&](int b, int e) {
      gather_bond_positions(world.bonds, st, b, e);
    }, 8192);
    world.pool().parallel_for(st.moving, [&](int b, int e) {
      compute_bond_terms(world.bonds, b, e);
    }, 1024);
    world.pool().parallel_for(st.moving, [&](int b, int e) {
      compute_bond_forces(world.bonds, st, b, e, st.bond);
    }, 1024);
  }
  {
    PhaseTimer t(world.profile, Phase::Contacts, timed, kProfileWeight);
    world.pool().parallel_for(st.moving, [&](int b, int e) {
      compute_contact_forces(world.contacts, st, b, e, st.contact);
    }, 1024);
  }
}

void evaluate_memory(World& world) {
  for_each_entity(world, "Remember", world.state.m_next, "memory (from the plugin's Remember)",
                  [&](int e) { remember_entity(world, e); });
}

void step(World& world) {
  // The other methods (integrator.h); substep with k = 1 is the paper's step.
  if (world.settings.method != Method::Paper &&
      !(world.settings.method == Method::Substep && world.settings.substeps == 1)) {
    advance_one_T(world);
    return;
  }
  paper_step(world);
}

namespace {

// The phases one job each, rows cut evenly (when the parts of RowParts are
// not aligned: one entity holds most of the world).
void run_phases_one_by_one(World& world, bool timed) {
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
        part_finite[k] = integrate_rows(st, world.settings.time_step, first, last);
      }
    }, 1);
    if (std::find(part_finite.begin(), part_finite.end(), 0) != part_finite.end()) {
      for (int i = 0; i < st.moving; ++i) {
        if (!st.v_next.col(i).allFinite()) fail_diverged(world, i, "velocity is not finite");
        if (!st.p_next.col(i).allFinite()) fail_diverged(world, i, "position is not finite");
      }
    }
  }
  {
    PhaseTimer t(world.profile, Phase::Remember, timed, kProfileWeight);
    evaluate_memory(world);
  }
}

}  // namespace

void paper_step(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
  const bool check_stretch = (world.step_count + 1) % kStretchCheckEvery == 0;
  const RowParts& parts = world.row_parts();
  int runaway = st.moving;  // lowest row with a runaway bond (aligned path)
  if (parts.aligned) {
    // Candidates first (C needs them), then every other phase in one job per
    // part (with the runaway check of the new positions).
    update_candidates(world);
    const std::vector<double>* limits = check_stretch ? runaway_limits(world) : nullptr;
    const bool ahead = world.contacts.wants_ahead();
    try {
      runaway = run_fused_phases(world, parts, timed, kProfileWeight, limits);
    } catch (...) {
      // Rows rebuilt ahead may be of positions that are never committed.
      if (ahead) world.contacts.init(st, world.contacts.skin());
      throw;
    }
    st.commit();
    if (ahead) world.contacts.accept_ahead();
  } else {
    run_phases_one_by_one(world, timed);
    st.commit();
  }
  ++world.step_count;
  ++world.profile.steps;
  ++world.profile.evaluations;
  world.profile.pair_evaluations +=
      static_cast<std::int64_t>(world.bonds.entries() + world.contacts.entries());
  world.profile.contact_evaluations += static_cast<std::int64_t>(world.contacts.entries());
  if (runaway < st.moving) fail_runaway(world, runaway);
  if (check_stretch && !parts.aligned) check_runaway_stretch(world);
}

void run(World& world, std::int64_t count) {
  for (std::int64_t s = 0; s < count; ++s) step(world);
}

}  // namespace sixmat
