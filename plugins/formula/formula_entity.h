// The Entity of a compiled formula file (docs/formulas.md): each plugin-API
// call evaluates the particle's rule of that kind, in ascending i.
#pragma once

#include <memory>

#include "block_evaluator.h"
#include "evaluator.h"
#include "program.h"
#include "sixmat/plugin_api.h"

namespace sixmat::formula {

class FormulaEntity final : public Entity {
 public:
  explicit FormulaEntity(std::shared_ptr<const Program> program);

  int particle_count() const override { return prog_->count; }
  void initial_state(EntityInit& init) const override;
  bool bonded(int i, int j, const ConstColumns& p0) const override;
  bool list_bonds(const ConstColumns& p0, BondList& out) const override;
  CollisionFilter collision_filter(int i) const override;
  bool collides_own(int i, int j, const ConstColumns& p0) const override;
  void react(const StepContext& ctx, MutableColumns r) override;
  void remember(const StepContext& ctx, MutableColumns m_next) override;
  const char* part_name(int i) const override;
  int observable_count() const override { return static_cast<int>(prog_->observables.size()); }
  const char* observable_name(int k) const override;
  double observable(int k) const override;

 private:
  bool pair_rule(const std::vector<int>& rule, int i, int j, const ConstColumns& p0) const;
  void bind_step(const StepContext& ctx);

  // The particles that share one rule, ascending: evaluated as one block.
  struct Group {
    int node = -1;
    std::vector<int> particles;
  };
  static std::vector<Group> groups(const std::vector<int>& rule);
  void run_groups(const std::vector<Group>& groups, MutableColumns out);

  std::shared_ptr<const Program> prog_;
  Evaluator eval_;
  BlockEvaluator block_;
  Frame frame_;  // React and Remember: one call at a time per object
  std::vector<Group> r_groups_, m_groups_;
  std::vector<Value> values_;
  std::vector<double> observed_;
  std::vector<int> part_of_;  // first part holding i, -1 for none
};

}  // namespace sixmat::formula
