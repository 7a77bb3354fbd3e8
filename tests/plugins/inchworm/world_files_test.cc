// The ready-made inchworm worlds (worlds/*.toml) load through the plugins and
// build the same initial state as the C++ scenes the other tests run, so the
// figures those tests check are the figures of the shipped worlds.
#include <gtest/gtest.h>

#include <filesystem>

#include "inchworm_scenes.h"
#include "rough_road.h"
#include "world_loader.h"

namespace sixmat::testing {
namespace {

std::unique_ptr<World> load(const char* name, WorldDefinition* def_out = nullptr) {
  PluginRegistry registry({std::filesystem::path(SIXMAT_BUILD_PLUGIN_DIR)});
  const WorldDefinition def =
      read_world_file(std::filesystem::path(SIXMAT_SOURCE_DIR) / "worlds" / name, registry);
  if (def_out) *def_out = def;
  return build_world(def);
}

// Same layout and the same initial p, p0, m, v and d, bit for bit.
void expect_same_start(const World& loaded, const World& built) {
  ASSERT_EQ(loaded.size(), built.size());
  ASSERT_EQ(loaded.moving(), built.moving());
  ASSERT_EQ(loaded.layout.entities.size(), built.layout.entities.size());
  for (std::size_t e = 0; e < built.layout.entities.size(); ++e) {
    EXPECT_EQ(loaded.layout.entities[e].block.first, built.layout.entities[e].block.first);
    EXPECT_EQ(loaded.layout.entities[e].block.count, built.layout.entities[e].block.count);
  }
  EXPECT_EQ(loaded.state.p, built.state.p);
  EXPECT_EQ(loaded.state.p0, built.state.p0);
  EXPECT_EQ(loaded.state.m, built.state.m);
  EXPECT_EQ(loaded.state.v, built.state.v);
  EXPECT_EQ(loaded.state.d, built.state.d);
  EXPECT_EQ(loaded.bonds.entries(), built.bonds.entries());
}

TEST(InchwormWorldFiles, FlatIsTheDefaultFlatRoadScene) {
  WorldDefinition def;
  auto loaded = load("inchworm_flat.toml", &def);
  EXPECT_EQ(def.simulation.time_step, 0.01);
  expect_same_start(*loaded, *inchworm_world(default_flat_road()));
}

TEST(InchwormWorldFiles, RoughRoadIsThePapersScene) {
  WorldDefinition def;
  auto loaded = load("inchworm_rough_road.toml", &def);
  EXPECT_EQ(def.simulation.steps, 40000);
  expect_same_start(*loaded, *inchworm_world(std::make_shared<terrains::RoughRoad>(),
                                             Placement{Eigen::Vector3d(23, 8.9703, 13.2), 0.0}));
}

// The scene of InchwormComposite.FarApartWormsMoveExactlyAsAlone.
TEST(InchwormWorldFiles, TwoInchwormsIsTheCompositeScene) {
  auto loaded = load("two_inchworms.toml");
  WorldBuilder b;
  b.add_entity("worm_left", "inchworm", make_inchworm(), Placement{Eigen::Vector3d(5, 0, 20), 0.0});
  b.add_entity("worm_right", "inchworm", make_inchworm(),
               Placement{Eigen::Vector3d(35, 0, 20), 0.0});
  b.add_terrain("road", "terrain", std::make_shared<PointsTerrain>(flat_points(80, 80)));
  expect_same_start(*loaded, *b.build(WorldSettings{}));
  // Every worm particle starts above the road's extent (0..79 in x and z).
  for (int i = 0; i < loaded->moving(); ++i) {
    EXPECT_GE(loaded->state.p(0, i), 0.0);
    EXPECT_LE(loaded->state.p(0, i), 79.0);
    EXPECT_GE(loaded->state.p(2, i), 0.0);
    EXPECT_LE(loaded->state.p(2, i), 79.0);
  }
}

}  // namespace
}  // namespace sixmat::testing
