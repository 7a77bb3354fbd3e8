// The paper's step (docs/model.md section 1), phase by phase in the model's
// order: R (React), the broad phase, B, C, integrate, M (Remember), commit.
// Every phase reads only the start-of-step state; the phases here are the
// formulas, written once; step/pieces.h runs them on threads.
#pragma once

#include <cstdint>

#include "world/world.h"

namespace sixmat {

/// Start-of-step context for entity e (what React and Remember see).
StepContext step_context(const World& world, int e);

/// R of entity e into its columns of state.r (zeroed first).
void react_entity(World& world, int e);
/// Brings the contact candidate lists up to date (the broad phase).
void broad_phase(World& world);
/// B of entities [e0, e1) into their rows of state.bond.
void bond_forces(World& world, int e0, int e1);
/// C of rows [r0, r1) into state.contact (the candidates must be current).
void contact_forces(World& world, int r0, int r1);
/// v' = ((d v + B) + C) + R and p' = p + t v' for rows [begin, end), written
/// component by component so the rounding is the formula's (the same bits
/// in every variant's lanes); false when a result is not finite.
bool integrate_rows(State& state, double t, int begin, int end, Simd simd);
/// m_next of entity e = M(p, m) (its columns of m on entry).
void remember_entity(World& world, int e);

/// The same phases over the whole world, each one job (the other methods'
/// evaluations, integrators/integrator.h): R into state.r; the broad phase,
/// then B into state.bond and C into state.contact; m_next = M(p, m).
void evaluate_reactions(World& world);
void evaluate_forces(World& world);
void evaluate_memory(World& world);

/// One step of the paper's scheme; every kStretchCheckEvery steps, the
/// runaway-stretch check of the new positions. Throws SimulationError
/// naming entity, particle, step and likely cause on a non-finite result or
/// a runaway bond.
void paper_step(World& world);

}  // namespace sixmat
