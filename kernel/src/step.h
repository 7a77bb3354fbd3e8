// The step: a short fixed script of phases (design.md section 1),
//   React (plugins) -> broad phase -> B -> C -> integrate -> Remember -> commit,
// the paper's scheme of model.md section 1 exactly. Every phase reads only
// the start-of-step state, so the paper step runs the broad phase, then the
// rest as one job per part of the rows (fused_phases.h), then the commit.
#pragma once

#include <cstdint>

#include "world.h"

namespace sixmat {

/// Start-of-step context for entity e (what React and Remember see).
StepContext step_context(const World& world, int e);

/// R of entity e into its columns of state.r (zeroed first).
void react_entity(World& world, int e);
/// m_next of entity e = M(p, m) (its columns of m on entry).
void remember_entity(World& world, int e);

/// R into state.r for every entity, from the start-of-step state.
void evaluate_reactions(World& world);
/// Brings the contact candidate lists up to date (the broad phase).
void update_candidates(World& world);
/// B into state.bond and C into state.contact (candidate lists refreshed first).
void evaluate_forces(World& world);
/// m_next = M(p, m) from the start-of-step state.
void evaluate_memory(World& world);

/// One step of the world's method (one T; integrator.h for the methods
/// other than the paper's), then the runaway-stretch check (divergence.h).
/// Throws SimulationError naming entity, particle, step and likely cause on
/// a non-finite result or a runaway bond.
void step(World& world);

/// The paper's step: v' = ((d v + B) + C) + R, p' = p + t v', m' = M(p, m); every
/// kStretchCheckEvery steps, the runaway-stretch check of the new positions.
void paper_step(World& world);

/// `count` steps.
void run(World& world, std::int64_t count);

}  // namespace sixmat
