// The formula file's parser and compiler on any bytes (docs/formulas.md
// section 5): every input is refused with messages or compiled; a compiled
// small entity is created and its starting state, bonds and a React run
// without a road. Nothing may crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "formula_factory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sixmat::EntityFactory factory;
  std::vector<std::string> errors;
  if (!sixmat::formula::make_formula_factory("fuzz.formula", text, factory, errors)) return 0;
  sixmat::ParamSet params;
  for (const sixmat::EntityKey& k : factory.keys) {
    sixmat::ParamValue v;
    v.type = k.type;
    v.number = k.default_number;
    v.text = k.default_string;
    params.set(k.key, v);
  }
  sixmat::PluginError err;
  auto entity = factory.create(params, err);
  if (!entity || entity->particle_count() > 2000) return 0;
  const int n = entity->particle_count();
  sixmat::EntityInit init;
  init.p0.setZero(3, n);
  init.m0.setZero(3, n);
  init.d.setZero(n);
  init.memory_is_position.assign(static_cast<std::size_t>(n), 0);
  entity->initial_state(init);
  const sixmat::ConstColumns p0(init.p0.data(), 3, n);
  sixmat::BondList bonds;
  if (!entity->list_bonds(p0, bonds) && n <= 200) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) (void)entity->bonded(i, j, p0);
    }
  }
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, n);
  struct NoRoad : sixmat::TerrainQueries {
    int count() const override { return 0; }
    int nearest(const Eigen::Vector3d&) const override { return -1; }
    bool any_within(const Eigen::Vector3d&, double) const override { return false; }
    bool any_near_half_line(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override { return false; }
    void visit_box(const Eigen::Vector3d&, const Eigen::Vector3d&, sixmat::TerrainVisitor&) const override {}
  } none;
  const sixmat::WorldView w(init.p0.data(), v.data(), init.m0.data(), init.p0.data(), n, n);
  const sixmat::StepContext ctx(w, sixmat::Block{0, n}, &none, 0, 0.01);
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, n);
  entity->react(ctx, sixmat::MutableColumns(out.data(), 3, n));
  out = init.m0;
  entity->remember(ctx, sixmat::MutableColumns(out.data(), 3, n));
  return 0;
}
