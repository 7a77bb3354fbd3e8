// Evaluates one rule for a whole list of particles at once: each node is
// visited once per list and its operation runs over the list, so the walk's
// cost is paid per rule, not per particle (React and Remember of a
// 60-particle body visit each node once, not 60 times). Conditions stay
// lazy: a branch or a right-hand side of and/or runs only for the particles
// that reach it. Every element is computed by the same operations as the
// one-particle Evaluator, so the results are the same bits.
#pragma once

#include <memory>
#include <vector>

#include "evaluator.h"

namespace sixmat::formula {

class BlockEvaluator {
 public:
  BlockEvaluator(const Program& prog, const Evaluator& scalar);

  /// out[e] = the value of `node` for particle idx[e], e < n.
  void eval(int node, const int* idx, int n, Value* out, Frame& f);

  /// A reduction (sum, min, max, argmin, argmax) of node `node`: its body
  /// over the whole range as one block, then folded in ascending k.
  Value reduce(int node, Frame& f);

  /// Below this many particles a list is evaluated particle by particle
  /// (a node's visit costs more than its few elements).
  static constexpr int kSmallList = 8;

 private:
  // Scratch space that never moves while in use: chunks kept for reuse.
  class Arena {
   public:
    template <class T>
    T* take(std::size_t n) {
      const std::size_t bytes = (n * sizeof(T) + 63) / 64 * 64;
      if (!chunks_.empty() && used_ >= last_start_ && used_ + bytes <= total_) {  // the common case
        unsigned char* at = chunks_.back().get() + (used_ - last_start_);
        used_ += bytes;
        return reinterpret_cast<T*>(at);
      }
      return reinterpret_cast<T*>(take_slow(bytes));
    }
    std::size_t mark() const { return used_; }
    void release(std::size_t mark) { used_ = mark; }

   private:
    std::vector<std::unique_ptr<unsigned char[]>> chunks_;
    std::vector<std::size_t> sizes_;
    unsigned char* take_slow(std::size_t bytes);
    std::size_t used_ = 0;  // bytes taken, over the chunks in order
    std::size_t total_ = 0;
    std::size_t last_start_ = 0;  // where the last chunk starts
  };

  void scalar_each(int node, const int* idx, int n, Value* out, Frame& f);
  int bound_ = -1;  // -1: lists hold particles i; else they hold the values of this bound index

  const Program& prog_;
  const Evaluator& scalar_;
  std::vector<std::uint8_t> varying_;  // per node: reads i (else one value serves every particle)
  std::vector<std::uint8_t> scalar_only_;  // per node: evaluated particle by particle (reductions)
  std::vector<int> table_of_;                 // per node: its table of values by i, or -1
  std::vector<std::vector<Value>> tables_;
  Arena arena_;
};

}  // namespace sixmat::formula
