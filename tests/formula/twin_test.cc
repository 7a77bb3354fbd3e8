// The formula worlds (worlds/formula_*.toml, entities in worlds/entities/)
// against their C++ twins: the same start, bonds and rules, and after 2,000
// (Inchworm) or 500 (Roller, both rim layouts) steps the same state to the
// bit. The formulas round in the order the plugins' code does, so nothing
// looser than equality is asked.
#include <gtest/gtest.h>

#include <filesystem>

#include "integrators/step.h"
#include "world_loader.h"

namespace sixmat::testing {
namespace {

std::unique_ptr<World> load(const char* name, const Overrides& overrides = {}) {
  PluginRegistry registry({std::filesystem::path(SIXMAT_BUILD_PLUGIN_DIR)});
  const WorldDefinition def = read_world_file(std::filesystem::path(SIXMAT_SOURCE_DIR) / "worlds" / name,
                                              registry, LoadLimits{}, overrides);
  return build_world(def);
}

void expect_same_state(const World& a, const World& b, const char* when) {
  ASSERT_EQ(a.size(), b.size()) << when;
  EXPECT_EQ(a.state.p, b.state.p) << when;
  EXPECT_EQ(a.state.v, b.state.v) << when;
  EXPECT_EQ(a.state.m, b.state.m) << when;
}

void expect_twins(const char* cpp, const char* formula, int steps, const Overrides& cpp_set = {},
                  const Overrides& formula_set = {}) {
  auto a = load(cpp, cpp_set);
  auto b = load(formula, formula_set);
  ASSERT_EQ(a->moving(), b->moving());
  EXPECT_EQ(a->state.p0, b->state.p0);
  EXPECT_EQ(a->state.d, b->state.d);
  EXPECT_EQ(a->bonds.entries(), b->bonds.entries());
  expect_same_state(*a, *b, "at the start");
  for (int s = 1; s <= steps; ++s) {
    step(*a);
    step(*b);
    if (s % 250 == 0 || s == steps) {
      expect_same_state(*a, *b, ("after step " + std::to_string(s)).c_str());
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(FormulaTwins, InchwormFlatRoad2000Steps) {
  expect_twins("inchworm_flat.toml", "formula_inchworm_flat.toml", 2000);
}

TEST(FormulaTwins, InchwormRoughRoad2000Steps) {
  expect_twins("inchworm_rough_road.toml", "formula_inchworm_rough_road.toml", 2000);
}

TEST(FormulaTwins, RollerFlatPaperRim500Steps) {
  expect_twins("roller_flat.toml", "formula_roller_flat.toml", 500);
}

TEST(FormulaTwins, RollerFlatDistinctRim500Steps) {
  const Overrides distinct = {{"entity.roller.rim", "\"distinct\""}};
  expect_twins("roller_flat.toml", "formula_roller_flat.toml", 500, distinct, distinct);
}

// Keys reach the formulas as they reach the plugin: a changed muscle gives
// the plugin's trajectory with that muscle, and differs from the default's.
TEST(FormulaTwins, InchwormKeysAsThePlugins) {
  const Overrides strong = {{"entity.worm.muscle", "0.15"}, {"entity.worm.half_cycle", "400"}};
  expect_twins("inchworm_flat.toml", "formula_inchworm_flat.toml", 900, strong, strong);
  auto changed = load("formula_inchworm_flat.toml", strong);
  auto plain = load("formula_inchworm_flat.toml");
  for (int s = 0; s < 500; ++s) {
    step(*changed);
    step(*plain);
  }
  EXPECT_NE(changed->state.p, plain->state.p);
}

// Placed, turned, replicated and jittered as a C++ entity: a crowd of four
// formula Inchworms equals the crowd of four plugin Inchworms.
TEST(FormulaTwins, ReplicatedJitteredCrowd) {
  auto world = [](const std::string& plugin) {
    const std::string text =
        "[simulation]\nsteps = 300\n"
        "[[entity]]\nname = \"crowd\"\n" + plugin +
        "position = [5.0, 0.0, 10.0]\nyaw = 30.0\n"
        "replicate = { count = [2, 1, 2], offset = [25.0, 0.0, 25.0] }\n"
        "jitter = { position = 0.01, velocity = 0.02, seed = 7 }\n"
        "[[terrain]]\nplugin = \"terrain\"\nshape = \"flat\"\nsize = [70, 70]\n";
    PluginRegistry registry({std::filesystem::path(SIXMAT_BUILD_PLUGIN_DIR)});
    return build_world(read_world_text(text, (std::filesystem::path(SIXMAT_SOURCE_DIR) / "worlds" / "crowd.toml").string(),
                                       registry, LoadLimits{}, {}));
  };
  auto a = world("plugin = \"inchworm\"\n");
  auto b = world("plugin = \"formula\"\nfile = \"entities/inchworm.formula\"\n");
  ASSERT_EQ(a->layout.entities.size(), 4u);
  ASSERT_EQ(b->layout.entities.size(), 4u);
  EXPECT_EQ(a->bonds.entries(), b->bonds.entries());
  expect_same_state(*a, *b, "at the start");
  for (int s = 0; s < 300; ++s) {
    step(*a);
    step(*b);
  }
  expect_same_state(*a, *b, "after 300 steps");
}

// The observables the plugins report, under the same names and values.
TEST(FormulaTwins, ObservablesAsThePlugins) {
  for (const char* pair : {"inchworm", "roller"}) {
    const std::string cpp = std::string(pair) + (pair[0] == 'i' ? "_rough_road.toml" : "_flat.toml");
    const std::string formula = "formula_" + cpp;
    auto a = load(cpp.c_str());
    auto b = load(formula.c_str());
    for (int s = 0; s < 300; ++s) {
      step(*a);
      step(*b);
    }
    const Entity& ea = *a->layout.entities[0].entity;
    const Entity& eb = *b->layout.entities[0].entity;
    ASSERT_EQ(ea.observable_count(), eb.observable_count()) << pair;
    for (int k = 0; k < ea.observable_count(); ++k) {
      EXPECT_STREQ(ea.observable_name(k), eb.observable_name(k)) << pair;
      EXPECT_EQ(ea.observable(k), eb.observable(k)) << pair << " " << ea.observable_name(k);
    }
    for (int i = 0; i < ea.particle_count(); ++i) EXPECT_STREQ(ea.part_name(i), eb.part_name(i)) << pair << " " << i;
  }
}

}  // namespace
}  // namespace sixmat::testing
