// The paper step's R, M, B, C and integration as one job over the parts of
// the moving rows (row_parts.h), each part in a few pieces cut at entity
// boundaries: a piece runs React and Remember for its entities, then B, C and
// v', p' for its rows, all from the start-of-step state, so the pieces never
// wait for each other. Thread k runs part k's pieces first (every core keeps
// to its own rows), then helps with what is left of the others.
#pragma once

#include "row_parts.h"
#include "world.h"

namespace sixmat {

/// v' = ((d v + B) + C) + R and p' = p + t v' for rows [begin, end), written
/// component by component so the rounding is the formula's; false when a
/// result is not finite.
bool integrate_rows(State& state, double t, int begin, int end);

/// Fills state.r, m_next, bond, contact, v_next and p_next over `parts`
/// (which must be aligned); the contact candidates must be current. On a
/// timed step the phases' times, measured in the first piece and scaled to
/// the job's wall time, go to the profile. Throws SimulationError as the
/// phases run one by one would: React's faults first, then a non-finite
/// result, then Remember's. With runaway_limits (divergence.h), each piece
/// also checks its rows of p_next for a runaway bond; returns the lowest row
/// with one (state.moving: none), for the caller to raise after the commit.
/// Each piece also does the next update's work on its rows of p_next
/// (ContactCandidates::ahead); the caller accepts it after the commit, or
/// resets the candidates when this throws.
int run_fused_phases(World& world, const RowParts& parts, bool timed, double weight,
                     const std::vector<double>* runaway_limits = nullptr);

}  // namespace sixmat
