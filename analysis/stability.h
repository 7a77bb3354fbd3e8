// Linear stability of the step (docs/model.md section 6). Near rest each bond
// contributes 2 u u^T (u the unit rest direction; a rest-length-0 bond the
// identity) to a stiffness matrix K, the negative Jacobian of B at p0. The
// paper's step v' = d v - K x, x' = x + t v' is stable when
// t lambda_max(K) < 2 (1 + d); the other explicit methods' limits on their
// step h follow from the same mode (docs/methods.md).
#pragma once

#include <Eigen/SparseCore>
#include <string>

#include "sixmat/method.h"
#include "sixmat/stability.h"
#include "world/world.h"

namespace sixmat {

/// K of one entity's bonds at its p0, in its local indices (3 count square, unknown 3 i + component).
Eigen::SparseMatrix<double> stiffness_matrix(const World& world, int entity);

struct PowerIteration {
  double lambda = 0.0;  // Rayleigh quotient at the end
  int iterations = 0;
  bool converged = false;
};

/// The largest eigenvalue of a symmetric positive semi-definite matrix by
/// power iteration from a fixed pseudo-random start (deterministic), until the
/// Rayleigh quotient changes by less than tol relative, or max_iterations.
PowerIteration power_iteration(const Eigen::SparseMatrix<double>& k, double tol = 1e-10,
                               int max_iterations = 20000);

/// lambda_max(K) over the world's entities. Entities with the same bond rows,
/// damping and local rest geometry (copies of one entity) are computed once.
StabilityPrediction predict_stability(const World& world);

/// The same for entity e alone (entity -1 when it has no bonds).
StabilityPrediction predict_entity_stability(const World& world, int e);

/// "t = 0.029 is above the predicted stability limit 0.0270 of the paper scheme
/// (lambda_max(K) = 147.9 in entity 'roller'; docs/model.md section 6)", or the
/// reading for the world's own method and step; within10 reports a step
/// within 10% of the limit as such.
std::string stability_verdict(const World& world, const StabilityPrediction& s);

/// 0: below 90% of the limit; 1: within 10% of it; 2: beyond it.
int stability_level(const World& world, const StabilityPrediction& s);

}  // namespace sixmat
