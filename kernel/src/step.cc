#include "step.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "divergence.h"
#include "integrator.h"

namespace sixmat {

StepContext step_context(const World& world, int e) {
  return StepContext(world.state.view(), world.layout.entities[e].block, &world.grid,
                     world.step_count, world.settings.time_step);
}

namespace {

MutableColumns own_columns(Eigen::Matrix3Xd& m, Block b) {
  return MutableColumns(m.data() + 3 * static_cast<std::ptrdiff_t>(b.first), 3, b.count);
}

[[noreturn]] void fail_non_finite(const World& world, int g, const char* what) {
  throw SimulationError("step " + std::to_string(world.step_count + 1) + ": " +
                        world.layout.describe(g) + ": " + what + " is not finite");
}

}  // namespace

// Runs f(e) for every entity on the pool, then checks the entity's rows of
// `out` for non-finite values there too (while they are in cache). An
// exception from plugin code must not escape a worker thread (that would end
// the process): it is kept, and the lowest entity's is rethrown naming
// plugin, entity and step; failing that, the lowest non-finite particle is
// reported as `value`.
template <class F>
void for_each_entity(World& world, const char* what, const Eigen::Matrix3Xd& out, const char* value,
                     F&& f) {
  const int entities = static_cast<int>(world.layout.entities.size());
  std::vector<std::string> failures(entities);
  std::vector<int> non_finite(entities, -1);
  world.pool().parallel_for(entities, [&](int begin, int end) {
    for (int e = begin; e < end; ++e) {
      try {
        f(e);
      } catch (const std::exception& ex) {
        failures[e] = ex.what();
        continue;
      } catch (...) {
        failures[e] = "unknown exception";
        continue;
      }
      const Block b = world.layout.entities[e].block;
      for (int i = b.first; i < b.first + b.count && non_finite[e] < 0; ++i) {
        if (!std::isfinite(out(0, i)) || !std::isfinite(out(1, i)) || !std::isfinite(out(2, i))) non_finite[e] = i;
      }
    }
  }, 8);
  for (int e = 0; e < entities; ++e) {
    if (failures[e].empty()) continue;
    const EntitySlot& slot = world.layout.entities[e];
    throw SimulationError("step " + std::to_string(world.step_count + 1) + ": entity '" + slot.name +
                          "' (plugin " + slot.plugin + "): " + what + " threw: " + failures[e]);
  }
  for (int e = 0; e < entities; ++e) {
    if (non_finite[e] >= 0) fail_non_finite(world, non_finite[e], value);
  }
}

void evaluate_reactions(World& world) {
  State& st = world.state;
  for_each_entity(world, "React", st.r, "R (from the plugin's React)", [&](int e) {
    const EntitySlot& slot = world.layout.entities[e];
    MutableColumns r = own_columns(st.r, slot.block);
    r.setZero();
    slot.entity->react(step_context(world, e), r);
  });
}

namespace {
// Whether this step's phases are timed (see kProfileEvery).
bool timed_step(const World& world) { return world.step_count % kProfileEvery == 0; }
constexpr double kProfileWeight = static_cast<double>(kProfileEvery);
}  // namespace

void evaluate_forces(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
  {
    PhaseTimer t(world.profile, Phase::BroadPhase, timed, kProfileWeight);
    world.contacts.update(st, world.collisions, world.grid, world.pool());
  }
  {
    PhaseTimer t(world.profile, Phase::Bonds, timed, kProfileWeight);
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
  State& st = world.state;
  for_each_entity(world, "Remember", st.m_next, "memory (from the plugin's Remember)", [&](int e) {
    const EntitySlot& slot = world.layout.entities[e];
    MutableColumns own = own_columns(st.m_next, slot.block);
    own = st.m.middleCols(slot.block.first, slot.block.count);
    slot.entity->remember(step_context(world, e), own);
  });
}

namespace {

// v' = ((d v + B) + C) + R and p' = p + t v' for rows [begin, end), written
// component by component so the rounding is the formula's.
bool integrate_rows(State& st, double t, int begin, int end) {
  bool finite = true;
  for (int i = begin; i < end; ++i) {
    const double d = st.d[i];
    for (int a = 0; a < 3; ++a) {
      const double v = ((d * st.v(a, i) + st.bond(a, i)) + st.contact(a, i)) + st.r(a, i);
      const double p = st.p(a, i) + t * v;
      st.v_next(a, i) = v;
      st.p_next(a, i) = p;
      finite = finite && std::isfinite(p) && std::isfinite(v);
    }
  }
  return finite;
}

}  // namespace

void step(World& world) {
  // The other methods (integrator.h); substep with k = 1 is the paper's step.
  if (world.settings.method != Method::Paper &&
      !(world.settings.method == Method::Substep && world.settings.substeps == 1)) {
    advance_one_T(world);
    return;
  }
  paper_step(world);
  if (world.step_count % kStretchCheckEvery == 0) check_runaway_stretch(world);
}

void paper_step(World& world) {
  State& st = world.state;
  const bool timed = timed_step(world);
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
    const bool finite = std::find(part_finite.begin(), part_finite.end(), 0) == part_finite.end();
    if (!finite) {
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
  world.pool().parallel_for(st.moving, [&](int b, int e) { st.commit_rows(b, e); }, 4096);
  ++world.step_count;
  ++world.profile.steps;
  ++world.profile.evaluations;
  world.profile.pair_evaluations +=
      static_cast<std::int64_t>(world.bonds.entries() + world.contacts.entries());
  world.profile.contact_evaluations += static_cast<std::int64_t>(world.contacts.entries());
}

void run(World& world, std::int64_t count) {
  for (std::int64_t s = 0; s < count; ++s) step(world);
}

}  // namespace sixmat
