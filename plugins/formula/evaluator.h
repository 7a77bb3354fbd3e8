// Evaluates a Program's nodes: a walk over the flat node array, numbers and
// vectors by value, each operation rounded in the order the formula prints it
// (component by component, left to right, no fused multiply-add).
#pragma once

#include <cstdint>
#include <vector>

#include "apply.h"
#include "program.h"
#include "sixmat/queries.h"

namespace sixmat::formula {

/// What a formula reads. The arrays are 3 x count, column-major (own block,
/// local indices); world_p is the whole world's positions (for the road).
class BlockEvaluator;

struct Frame {
  const double* p = nullptr;
  const double* v = nullptr;
  const double* m = nullptr;
  const double* p0 = nullptr;
  const double* world_p = nullptr;
  const TerrainQueries* terrain = nullptr;
  double i = 0.0, j = 0.0;
  std::vector<double> vars;
  std::vector<Value> lets;
  std::vector<std::uint64_t> let_stamp;
  std::uint64_t call_stamp = 1;      // uniform lets are valid for one call
  std::uint64_t particle_stamp = 2;  // lets of i for one particle
  std::uint64_t counter = 2;
  /// Set in React and Remember: reductions run over their range as a block.
  BlockEvaluator* block = nullptr;

  explicit Frame(const Program& prog)
      : vars(static_cast<std::size_t>(prog.var_count), 0.0),
        lets(static_cast<std::size_t>(prog.let_count)),
        let_stamp(static_cast<std::size_t>(prog.let_count), 0) {}
  /// A new call (React, Remember, a load-time table): every let is stale.
  void new_call() {
    call_stamp = ++counter;
    particle_stamp = ++counter;
  }
  /// A new particle (or pair) within the call: lets of i are stale.
  void new_particle() { particle_stamp = ++counter; }
};

class Evaluator {
 public:
  explicit Evaluator(const Program& prog) : prog_(prog) {}
  Value eval(int node, Frame& f) const;
  double number(int node, Frame& f) const { return eval(node, f).x; }

 private:
  const Program& prog_;
};

}  // namespace sixmat::formula
