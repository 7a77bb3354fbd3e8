// The step: a short fixed script of phases (design.md section 1),
//   React (plugins) -> broad phase -> B -> C -> integrate -> Remember -> commit,
// the paper's scheme of model.md section 1 exactly.
#pragma once

#include <cstdint>

#include "world.h"

namespace sixmat {

/// Start-of-step context for entity e (what React and Remember see).
StepContext step_context(const World& world, int e);

/// R into state.r for every entity, from the start-of-step state.
void evaluate_reactions(World& world);
/// B into state.bond and C into state.contact (candidate lists refreshed first).
void evaluate_forces(World& world);
/// m_next = M(p, m) from the start-of-step state.
void evaluate_memory(World& world);

/// One step: v' = ((d v + B) + C) + R, p' = p + t v', m' = M(p, m).
/// Throws SimulationError naming entity, particle and step on a non-finite result.
void step(World& world);

/// `count` steps.
void run(World& world, std::int64_t count);

}  // namespace sixmat
