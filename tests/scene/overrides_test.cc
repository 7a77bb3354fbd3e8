// --set KEY=VALUE (overrides.h): every kind of key of a world file reaches the
// definition as if the file had said it, and every bad override is reported
// naming "--set KEY=VALUE", with the checks and words of the file's own keys.
#include <gtest/gtest.h>

#include <string>

#include "scene_test_util.h"

namespace sixmat {
namespace {

using test::kTwoEntities;
using test::load_error;

WorldDefinition read(const std::string& text, const Overrides& overrides) {
  PluginRegistry registry = test::build_tree_registry();
  return read_world_text(text, "world.toml", registry, {}, overrides);
}

const ComponentDef& entity(const WorldDefinition& def, const std::string& name) {
  for (const ComponentDef& c : def.entities) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no entity " + name);
}

void expect_message(const std::string& text, const Overrides& overrides, const std::string& expected) {
  const std::string got = load_error(text, overrides);
  EXPECT_NE(got.find(expected), std::string::npos) << "expected: " << expected << "\n got: " << got;
}

// --- every kind of key ---------------------------------------------------------

TEST(Overrides, SimulationKeysOfEveryType) {
  const WorldDefinition def = read(kTwoEntities, {{"simulation.time_step", "0.005"},
                                                  {"simulation.steps", "77"},
                                                  {"simulation.method", "verlet"},  // text: a string
                                                  {"simulation.collide_entities", "false"}});
  EXPECT_EQ(def.simulation.time_step, 0.005);
  EXPECT_EQ(def.simulation.steps, 77);
  EXPECT_EQ(def.simulation.method, Method::Verlet);
  EXPECT_FALSE(def.simulation.collide_entities);
}

TEST(Overrides, TablesTheFileLacksAreMade) {
  const std::string no_tables = R"(
[[entity]]
name = "worm"
plugin = "inchworm"
)";
  const WorldDefinition def =
      read(no_tables, {{"simulation.threads", "2"}, {"output.image_size", "[640, 480]"}, {"output.trajectory", "t.xyz"}});
  EXPECT_EQ(def.simulation.threads, 2);
  EXPECT_EQ(def.output.image_size, (std::vector<double>{640, 480}));
  EXPECT_EQ(def.output.trajectory, "t.xyz");
}

TEST(Overrides, EntityPlacementWholeAndByElement) {
  const WorldDefinition def = read(kTwoEntities, {{"entity.roller.position", "[1, 2, 3]"},
                                                  {"entity.roller.position.2", "7.5"},
                                                  {"entity.worm.yaw", "5"}});
  EXPECT_EQ(entity(def, "roller").placement.position, Eigen::Vector3d(1, 2, 7.5));
  EXPECT_EQ(entity(def, "worm").placement.yaw_degrees, 5.0);
  // The file's own other elements stay: only element 0 changes.
  const WorldDefinition one = read(kTwoEntities, {{"entity.worm.position.0", "-4"}});
  EXPECT_EQ(entity(one, "worm").placement.position, Eigen::Vector3d(-4, 8.9703, 13.2));
}

TEST(Overrides, PluginParametersOfEveryType) {
  const WorldDefinition def = read(kTwoEntities, {{"entity.roller.rim", "distinct"},        // string, unquoted
                                                  {"entity.roller.gravity", "0.25"},        // number
                                                  {"entity.worm.half_cycle", "500"},        // integer
                                                  {"terrain.road.tiles", "[2, 1]"}});       // list, by name
  EXPECT_EQ(entity(def, "roller").params.text("rim"), "distinct");
  EXPECT_EQ(entity(def, "roller").params.number("gravity"), 0.25);
  EXPECT_EQ(entity(def, "worm").params.integer("half_cycle"), 500);
  EXPECT_EQ(def.terrains[0].params.list("tiles"), (std::vector<double>{2, 1}));
  // A value written where the override put it: its place is the override.
  EXPECT_EQ(entity(def, "roller").params.value("gravity").place.file, "--set entity.roller.gravity=0.25");
}

TEST(Overrides, TerrainByIndex) {
  const WorldDefinition def = read(kTwoEntities, {{"terrain.0.shape", "\"flat\""}, {"terrain.0.size", "[30, 40]"}});
  EXPECT_EQ(def.terrains[0].params.text("shape"), "flat");
  EXPECT_EQ(def.terrains[0].params.list("size"), (std::vector<double>{30, 40}));
}

TEST(Overrides, NestedTablesAndInitialMotion) {
  const WorldDefinition def = read(kTwoEntities, {{"entity.worm.jitter.position", "0.05"},
                                                  {"entity.worm.jitter.seed", "7"},
                                                  {"entity.roller.velocity", "[1, 0, -2]"}});
  EXPECT_EQ(entity(def, "worm").initial.jitter_position, 0.05);
  EXPECT_EQ(entity(def, "worm").initial.jitter_seed, 7u);
  EXPECT_EQ(entity(def, "roller").initial.velocity, Eigen::Vector3d(1, 0, -2));
  // Into an inline table the file wrote.
  const std::string jittered = std::string(kTwoEntities) + "\n[[entity]]\nname = \"w2\"\nplugin = \"inchworm\"\n"
                                                           "jitter = { position = 0.1, seed = 3 }\n";
  const WorldDefinition two = read(jittered, {{"entity.w2.jitter.seed", "4"}});
  EXPECT_EQ(entity(two, "w2").initial.jitter_seed, 4u);
  EXPECT_EQ(entity(two, "w2").initial.jitter_position, 0.1);
}

TEST(Overrides, ReplicateOfAnEntity) {
  const std::string crowd = R"(
[[entity]]
name = "crowd"
plugin = "inchworm"
replicate = { count = [2, 1, 1], offset = [5, 0, 0] }
)";
  const WorldDefinition def = read(crowd, {{"entity.crowd.replicate.count", "[3, 1, 2]"}});
  EXPECT_EQ(def.entities.size(), 6u);
  expect_message(crowd, {{"entity.crowd_1.yaw", "5"}},
                 "--set entity.crowd_1.yaw=5: no entity 'crowd_1' (entities: crowd); a copy made by replicate is set "
                 "through the [[entity]] it comes from");
}

TEST(Overrides, TheEffectiveWorldIsKept) {
  const WorldDefinition def = read(kTwoEntities, {{"simulation.steps", "5"}});
  EXPECT_NE(def.text.find("# world.toml with --set simulation.steps=5"), std::string::npos) << def.text;
  PluginRegistry registry = test::build_tree_registry();
  const WorldDefinition again = read_world_text(def.text, "again.toml", registry);  // a checkpoint's text
  EXPECT_EQ(again.simulation.steps, 5);
}

TEST(Overrides, LaterOverridesWin) {
  const WorldDefinition def = read(kTwoEntities, {{"simulation.steps", "5"}, {"simulation.steps", "6"}});
  EXPECT_EQ(def.simulation.steps, 6);
}

// --- paths that name nothing -----------------------------------------------------

TEST(OverrideErrors, NoSuchEntityListsTheEntities) {
  const std::string one = R"(
[[entity]]
name = "roller"
plugin = "roller"
)";
  EXPECT_EQ(load_error(one, {{"entity.roler.yaw", "5"}}),
            "--set entity.roler.yaw=5: no entity 'roler' (entities: roller)");
}

TEST(OverrideErrors, NoSuchTerrain) {
  expect_message(kTwoEntities, {{"terrain.2.size", "[1, 1]"}}, "--set terrain.2.size=[1, 1]: no terrain '2' (terrains: road)");
}

TEST(OverrideErrors, BadPaths) {
  expect_message(kTwoEntities, {{"sim.time_step", "1"}},
                 "--set sim.time_step=1: unknown table 'sim' (simulation, output, entity, terrain)");
  expect_message(kTwoEntities, {{"simulation", "1"}}, "--set simulation=1: no key after 'simulation'");
  expect_message(kTwoEntities, {{"entity.roller", "1"}}, "--set entity.roller=1: expected entity.<name>.<key>");
  expect_message(kTwoEntities, {{"simulation..steps", "1"}}, "--set simulation..steps=1: a key path has no empty parts");
  expect_message(kTwoEntities, {{"entity.roller.position.0.x", "1"}},
                 "--set entity.roller.position.0.x=1: 'position[0]' is a float, not a table: no key 'x' in it");
  // A table the override makes where the file has no key: the reader says what the key must be.
  expect_message(kTwoEntities, {{"entity.roller.yaw.x", "1"}},
                 "--set entity.roller.yaw.x=1: 'yaw' must be a number, not a table");
  expect_message(kTwoEntities, {{"entity.roller.position.3", "1"}},
                 "--set entity.roller.position.3=1: 'position' has 3 elements; index 3 is past its end");
  expect_message(kTwoEntities, {{"entity.roller.position.x", "1"}},
                 "--set entity.roller.position.x=1: 'position' is an array: address its elements by index (0 to 2)");
}

// An empty key (Python's set={"": 1}, a sweep's set = { "" = 1 }) is refused, not read past its end.
TEST(OverrideErrors, EmptyKeyIsRefused) {
  expect_message(kTwoEntities, {{"", "1"}}, "--set =1: the key is empty");
  expect_message(kTwoEntities, {{".", "1"}}, "--set .=1: a key path has no empty parts");
}

TEST(OverrideErrors, MalformedValue) {
  expect_message(kTwoEntities, {{"entity.roller.position", "[1, 2"}},
                 "--set entity.roller.position=[1, 2: malformed TOML value");
}

// --- values that the file's checks refuse, named by the override -------------------

TEST(OverrideErrors, ValuesMeetTheFilesChecks) {
  expect_message(kTwoEntities, {{"simulation.time_step", "-1"}},
                 "--set simulation.time_step=-1: 'time_step' must be positive, not -1");
  expect_message(kTwoEntities, {{"simulation.time_step", "abc"}},
                 "--set simulation.time_step=abc: 'time_step' must be a number, not a string");
  expect_message(kTwoEntities, {{"simulation.steps", "1.5"}},
                 "--set simulation.steps=1.5: 'steps' must be an integer, not a float");
  expect_message(kTwoEntities, {{"entity.roller.position", "[1, 2]"}},
                 "--set entity.roller.position=[1, 2]: 'position' must have 3 elements, not 2");
  expect_message(kTwoEntities, {{"entity.roller.rim", "bogus"}},
                 "--set entity.roller.rim=bogus: 'rim' = \"bogus\" is not one of: paper,distinct");
  expect_message(kTwoEntities, {{"entity.worm.damping", "1.5"}}, "--set entity.worm.damping=1.5: 'damping' = 1.5 is out of range");
  // The value as it reads back, never rounded into the range it is outside.
  expect_message(kTwoEntities, {{"entity.worm.damping", "1.0000000000000002"}},
                 "'damping' = 1.0000000000000002 is out of range: it must be between 0 and 1");
  expect_message(kTwoEntities, {{"entity.worm.muscle", "-0.000000000000001"}},
                 "'muscle' = -1e-15 is out of range: it must be between 0 and 10");
  expect_message(kTwoEntities, {{"entity.worm.bond_range", "0.39999999999999997"}},
                 "'bond_range' = 0.39999999999999997 is out of range: it must be between 0.4 and 20");
  expect_message(kTwoEntities, {{"entity.roller.velocity", "[0, 0, \"a\"]"}},
                 "--set entity.roller.velocity=[0, 0, \"a\"]: 'velocity[2]' must be a number, not a string");
}

TEST(OverrideErrors, KeysTheFileDoesNotKnow) {
  expect_message(kTwoEntities, {{"simulation.time_stp", "1"}},
                 "--set simulation.time_stp=1: unknown key 'time_stp' in [simulation]");
  expect_message(kTwoEntities, {{"entity.worm.musle", "1"}},
                 "--set entity.worm.musle=1: unknown key 'musle' for plugin 'inchworm'");
  expect_message(kTwoEntities, {{"entity.worm.jitter.foo", "1"}},
                 "--set entity.worm.jitter.foo=1: unknown key 'foo' in jitter");
}

TEST(OverrideErrors, APluginsRefusalNamesTheOverride) {
  expect_message(kTwoEntities, {{"terrain.road.size", "[10, 10]"}},
                 "--set terrain.road.size=[10, 10]: plugin 'terrain' (road): 'size': size applies only to shape");
}

TEST(OverrideErrors, EveryBadOverrideIsReported) {
  const std::string got = load_error(kTwoEntities, {{"entity.nope.yaw", "1"}, {"terrain.nope.size", "1"}});
  EXPECT_NE(got.find("--set entity.nope.yaw=1: no entity 'nope'"), std::string::npos) << got;
  EXPECT_NE(got.find("--set terrain.nope.size=1: no terrain 'nope'"), std::string::npos) << got;
}

TEST(OverrideErrors, TextWithoutEqualsSign) {
  try {
    parse_override("simulation.steps");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected KEY=VALUE"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_override("a.b=c=d"), (std::pair<std::string, std::string>{"a.b", "c=d"}));
}

}  // namespace
}  // namespace sixmat
