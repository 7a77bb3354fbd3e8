// Divergence detection of every run: the first non-finite
// position or velocity, or a runaway bond, stops the run with a message naming
// step, entity, particle and the likely cause (stability.h's prediction).
#pragma once

#include <string>
#include <vector>

#include "world/world.h"

namespace sixmat {

/// Runaway stretch is checked every this many steps of the paper method (a
/// pass over the bonds costs about a tenth of a step); every T-step of the others.
inline constexpr std::int64_t kStretchCheckEvery = 8;

/// Throws SimulationError: "step N: <entity and particle>: <what>; likely cause: ...".
[[noreturn]] void fail_diverged(World& world, int particle, const std::string& what);

/// The likely cause of a divergence of entity e: World::explain_divergence's
/// reading (the stability prediction, installed by the floors above), else
/// a generic one.
std::string divergence_cause(World& world, int e);

/// Throws SimulationError for the first particle whose velocity (checked
/// first) or position is not finite in `v`, `p` (3 x moving); returns when
/// all are finite.
void fail_non_finite_motion(World& world, const Eigen::Ref<const Eigen::Matrix3Xd>& v,
                            const Eigen::Ref<const Eigen::Matrix3Xd>& p);

/// Throws SimulationError naming the lowest particle of a bond longer than
/// settings.runaway_stretch (L + 1) in the current positions (0: no check).
void check_runaway_stretch(World& world);

/// The pieces of that check, for a step that runs it inside its own job:
/// the runaway length^2 of each bond pair (cached), or null when the check
/// is off; the lowest row in [begin, end) with a runaway bond in positions
/// `p` (state.p, or p_next before the commit), or end (a row's bonds stay
/// within its entity: rows cut at entity boundaries are checked apart); and
/// the error for row i in state.p, reported as found after the step that
/// made it.
const std::vector<double>* runaway_limits(World& world);
int first_runaway_row(const World& world, const Eigen::Ref<const Eigen::Matrix3Xd>& p, const std::vector<double>& limit_sq,
                      int begin, int end);
[[noreturn]] void fail_runaway(World& world, int i);

/// max over the bond pairs of | |p_j - p_i| - rest length | in the current positions.
double largest_bond_stretch(const World& world);

}  // namespace sixmat
