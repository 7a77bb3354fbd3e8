// Sweep files (docs/sweeps.md): what each key gives, every mistake reported
// at its file:line:col, the runs' values in product and zip order, the
// overrides of a run in the order that makes later ones win, the table's
// cells and a result's bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "run_result.h"
#include "sixmat/errors.h"
#include "sweep_spec.h"
#include "sweep_table.h"
#include "override_text.h"

namespace sixmat::sweep {
namespace {

SweepSpec read(const std::string& text) { return read_sweep_text(text, "s.toml", "/base"); }

std::string error_of(const std::string& text) {
  try {
    read(text);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

void expect_error(const std::string& text, const std::string& expected) {
  const std::string got = error_of(text);
  EXPECT_NE(got.find(expected), std::string::npos) << "expected: " << expected << "\n got: " << got;
}

std::vector<std::string> all_values(const Vary& v) {
  std::vector<std::string> out;
  for (long long k = 0; k < v.count(); ++k) out.push_back(v.value(k));
  return out;
}

TEST(SweepFile, EveryKey) {
  const SweepSpec s = read(R"(
[sweep]
world = "w.toml"
combine = "zip"
steps = 300
threads = 2
set = { "output.trajectory" = "", "entity.a.position" = [1, 2.5, 3] }

[[vary]]
key = "simulation.time_step"
values = [0.01, 0.02]

[[vary]]
key = "entity.a.jitter.seed"
seeds = 2

[record]
progress = false
displacement = true
metrics = false
wall_time = false
left_terrain = 0
every = 5

[output]
table = "t.csv"

[[plot]]
x = "simulation.time_step"
y = "a.speed"
file = "p.png"
y_label = "speed, length units per time unit"

[[share]]
name = "fast"
column = "a.speed"
above = 0.5
)");
  EXPECT_EQ(s.world, std::filesystem::path("/base/w.toml"));
  EXPECT_TRUE(s.zip);
  EXPECT_EQ(*s.steps, 300);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.set, (Overrides{{"output.trajectory", "\"\""}, {"entity.a.position", "[1, 2.5, 3]"}}));
  ASSERT_EQ(s.vary.size(), 2u);
  EXPECT_EQ(s.vary[0].values, (std::vector<std::string>{"0.01", "0.02"}));
  EXPECT_EQ(all_values(s.vary[1]), (std::vector<std::string>{"1", "2"}));
  EXPECT_FALSE(s.progress);
  EXPECT_FALSE(s.metrics);
  EXPECT_FALSE(s.wall_time);
  EXPECT_EQ(s.left_terrain, 0.0);
  EXPECT_EQ(s.every, 5);
  EXPECT_EQ(s.table, "t.csv");
  ASSERT_EQ(s.plots.size(), 1u);
  EXPECT_EQ(s.plots[0].y, "a.speed");
  EXPECT_EQ(s.plots[0].y_label, "speed, length units per time unit");
  EXPECT_EQ(s.plots[0].x_label, "");
  ASSERT_EQ(s.shares.size(), 1u);
  EXPECT_EQ(*s.shares[0].above, 0.5);
  EXPECT_EQ(run_count(s), 2);
  EXPECT_EQ(run_values(s, 1), (std::vector<std::string>{"0.02", "2"}));
}

TEST(SweepFile, Defaults) {
  const SweepSpec s = read("[sweep]\nworld = \"/abs/w.toml\"\n");
  EXPECT_EQ(s.world, std::filesystem::path("/abs/w.toml"));
  EXPECT_FALSE(s.zip);
  EXPECT_EQ(s.threads, 1);
  EXPECT_EQ(s.left_terrain, 5.0);
  EXPECT_EQ(s.table, "s.csv");  // the sweep file's stem
  EXPECT_EQ(run_count(s), 1);   // no [[vary]]: the world once
}

TEST(SweepFile, RangesRoundToTwelveDigitsAndKeepWholeNumbers) {
  const SweepSpec s = read(R"(
[sweep]
world = "w.toml"
[[vary]]
key = "simulation.time_step"
range = [0.005, 0.03, 0.005]
[[vary]]
key = "simulation.steps"
range = [10, 30, 10]
[[vary]]
key = "entity.a.yaw"
range = [5.0, -5.0, -2.5]
)");
  EXPECT_EQ(all_values(s.vary[0]), (std::vector<std::string>{"0.005", "0.01", "0.015", "0.02", "0.025", "0.03"}));
  EXPECT_EQ(all_values(s.vary[1]), (std::vector<std::string>{"10", "20", "30"}));
  EXPECT_EQ(all_values(s.vary[2]), (std::vector<std::string>{"5.0", "2.5", "0.0", "-2.5", "-5.0"}));
}

TEST(SweepFile, ProductOrderTheLastChangesFastest) {
  const SweepSpec s = read(R"(
[sweep]
world = "w.toml"
[[vary]]
key = "entity.a.position.0"
values = [1, 2]
[[vary]]
key = "entity.a.yaw"
values = ["a", "b", "c"]
)");
  ASSERT_EQ(run_count(s), 6);
  EXPECT_EQ(run_values(s, 0), (std::vector<std::string>{"1", "\"a\""}));
  EXPECT_EQ(run_values(s, 2), (std::vector<std::string>{"1", "\"c\""}));
  EXPECT_EQ(run_values(s, 3), (std::vector<std::string>{"2", "\"a\""}));
  // Later overrides win: the sweep's set, its steps, the command line's, the varied ones.
  SweepSpec t = s;
  t.set = {{"entity.a.yaw", "9"}};
  t.steps = 7;
  EXPECT_EQ(run_overrides(t, {{"simulation.steps", "8"}}, run_values(t, 5)),
            (Overrides{{"entity.a.yaw", "9"},
                       {"simulation.steps", "7"},
                       {"simulation.steps", "8"},
                       {"entity.a.position.0", "2"},
                       {"entity.a.yaw", "\"c\""}}));
}

TEST(SweepFile, MistakesAtTheirPlaces) {
  expect_error("[sweep]\nworld = 5\n", "s.toml:2:9: 'world' must be a string");
  expect_error("[sweep]\n", "s.toml:1:1: [sweep] needs 'world'");
  expect_error("world = \"w\"\n", "s.toml:1:1: unknown key 'world' in the sweep file");
  expect_error("[sweep]\nworld = \"w\"\ncombine = \"cross\"\n", "s.toml:3:11: 'combine' must be \"product\" or \"zip\"");
  expect_error("[sweep]\nworld = \"w\"\nsteps = 10\nduration = 1.0\n", "s.toml:4:12: give 'steps' or 'duration', not both");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"simulation.steps\"\n", "s.toml:3:1: [[vary]] needs exactly one of");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"time_step\"\nvalues = [1]\n",
               "s.toml:4:7: 'key' must be a path into the world");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"simulation.steps\"\nrange = [1, 10, 0]\n",
               "s.toml:5:17: the step of 'range' must be non-zero");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"simulation.steps\"\nvalues = []\n",
               "s.toml:5:10: 'values' must be a non-empty array");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"simulation.steps\"\nseeds = 0\n",
               "s.toml:5:9: 'seeds' = 0 is out of range");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"simulation.steps\"\nseeds = 2\n[[vary]]\nkey = "
               "\"simulation.steps\"\nseeds = 2\n",
               "s.toml:6:1: key 'simulation.steps' is varied twice (first at s.toml:3:1)");
  expect_error("[sweep]\nworld = \"w\"\ncombine = \"zip\"\n[[vary]]\nkey = \"simulation.steps\"\nseeds = 2\n[[vary]]\n"
               "key = \"entity.a.yaw\"\nseeds = 3\n",
               "s.toml:7:1: combine = \"zip\" needs lists of one length: this one has 3 values, the first 2");
  expect_error("[sweep]\nworld = \"w\"\n[record]\nleft_terrain = -1\n", "s.toml:4:16: 'left_terrain' = -1 is out of range");
  expect_error("[sweep]\nworld = \"w\"\n[record]\nwall = true\n", "s.toml:4:1: unknown key 'wall' in [record]");
  expect_error("[sweep]\nworld = \"w\"\n[[plot]]\nx = \"a\"\n", "s.toml:3:1: [[plot]] needs 'x', 'y' and 'file'");
  expect_error("[sweep]\nworld = \"w\"\n[[share]]\ncolumn = \"a\"\n", "s.toml:3:1: [[share]] needs 'column' and");
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"entity.a.yaw\"\nrange = [0, 1e9, 1e-3]\n",
               "'range' makes more than 10000000 values");
  expect_error("[sweep\n", "s.toml:1:7: malformed TOML");
  // All of a file's mistakes at once.
  const std::string both = error_of("[sweep]\nworld = 1\ncombine = 2\n");
  EXPECT_NE(both.find("s.toml:2:9"), std::string::npos) << both;
  EXPECT_NE(both.find("s.toml:3:11"), std::string::npos) << both;
}

TEST(SweepFile, TooManyRunsInAProduct) {
  expect_error("[sweep]\nworld = \"w\"\n[[vary]]\nkey = \"entity.a.yaw\"\nseeds = 10000\n[[vary]]\nkey = "
               "\"entity.b.yaw\"\nseeds = 10000\n",
               "the sweep makes more than 10000000 runs");
}

// Long lists are counted, never made, before the run limit is checked: five
// lists of 10^7 seeds (5 x 10^7 values, gigabytes as text) are refused at
// once, and the limit's own lists cost nothing until a run asks.
TEST(SweepFile, ListsAreCountedBeforeTheyAreMade) {
  std::string text = "[sweep]\nworld = \"w\"\n";
  for (int k = 0; k < 5; ++k) text += "[[vary]]\nkey = \"entity.e" + std::to_string(k) + ".seed\"\nseeds = 10000000\n";
  expect_error(text, "the sweep makes more than 10000000 runs");
  const SweepSpec s = read("[sweep]\nworld = \"w\"\ncombine = \"zip\"\n[[vary]]\nkey = \"entity.a.seed\"\nseeds = 10000000\n"
                           "[[vary]]\nkey = \"entity.a.yaw\"\nrange = [0, 9999999, 1]\n");
  EXPECT_EQ(run_count(s), 10'000'000);
  EXPECT_TRUE(s.vary[0].values.empty());
  EXPECT_EQ(run_values(s, 9'999'999), (std::vector<std::string>{"10000000", "9999999"}));
}

// [sweep] set takes world keys only: an empty key is an error at its place, not a crash of every run.
TEST(SweepFile, SetKeysArePathsIntoTheWorld) {
  expect_error("[sweep]\nworld = \"w\"\nset = { \"\" = 1 }\n", "s.toml:3:9: 'set' keys are paths into the world");
  expect_error("[sweep]\nworld = \"w\"\nset = { steps = 1 }\n", "s.toml:3:9: 'set' keys are paths into the world");
}

// The threads of each run: the one check of every door (0 to 256, 0 automatic).
TEST(SweepFile, ThreadsInTheCommonRange) {
  expect_error("[sweep]\nworld = \"w\"\nthreads = 1000\n", "s.toml:3:11: 'threads' = 1000 is out of range: it must be between 0 and 256");
  expect_error("[sweep]\nworld = \"w\"\nthreads = -1\n", "s.toml:3:11: 'threads' = -1 is out of range");
  EXPECT_EQ(read("[sweep]\nworld = \"w\"\nthreads = 256\n").threads, 256);
}

TEST(TomlText, ValuesWrittenBackAsTheyRead) {
  const toml::table t = toml::parse(R"(
i = 5
f = 5.0
g = 0.1
e = 1e-300
s = "a \"b\"\n"
b = true
a = [1, 2.5, [3]]
t = { x = 1, "y z" = "w" }
)");
  EXPECT_EQ(toml_text(*t.get("i")), "5");
  EXPECT_EQ(toml_text(*t.get("f")), "5.0");
  EXPECT_EQ(toml_text(*t.get("g")), "0.1");
  EXPECT_EQ(toml_text(*t.get("e")), "1e-300");
  EXPECT_EQ(toml_text(*t.get("s")), "\"a \\\"b\\\"\\u000a\"");
  EXPECT_EQ(toml_text(*t.get("b")), "true");
  EXPECT_EQ(toml_text(*t.get("a")), "[1, 2.5, [3]]");
  EXPECT_EQ(toml_text(*t.get("t")), "{ x = 1, \"y z\" = \"w\" }");
  // Each reads back to the same value, bit for bit.
  for (double x : {0.1, 1.0 / 3.0, 38.75, -0.0, 1e22, 5e-324}) {
    const toml::table back = toml::parse("v = " + float_text(x));
    const double y = back["v"].value<double>().value();
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << float_text(x);
  }
}

TEST(RunResult, BytesRoundTrip) {
  RunResult r;
  r.index = 12345678901LL;
  r.end = End::Diverged;
  r.steps = 77;
  r.end_step = 78;
  r.entity = "roller";
  r.particle = 42;
  r.message = std::string("step 78: \0 binary", 17);
  r.fields = {{"roller.dx", 0.1}, {"roller.speed", -1e-300}};
  r.wall_seconds = 0.25;
  r.dump = "index,entity\n";
  const RunResult b = decode(encode(r));
  EXPECT_EQ(b.index, r.index);
  EXPECT_EQ(b.end, r.end);
  EXPECT_EQ(b.steps, 77);
  EXPECT_EQ(b.end_step, 78);
  EXPECT_EQ(b.entity, "roller");
  EXPECT_EQ(b.particle, 42);
  EXPECT_EQ(b.message, r.message);
  EXPECT_EQ(b.fields, r.fields);
  EXPECT_EQ(b.wall_seconds, 0.25);
  EXPECT_EQ(b.dump, r.dump);
  std::string cut = encode(r);
  cut.pop_back();
  EXPECT_THROW(decode(cut), std::runtime_error);
  EXPECT_THROW(decode(encode(r) + "x"), std::runtime_error);
}

TEST(Table, ColumnsAndCells) {
  const SweepSpec s = read(R"(
[sweep]
world = "w.toml"
[[vary]]
key = "entity.a.position"
values = [[1, 2, 3]]
)");
  const Table t(s, {"a.dx", "a.speed"});
  EXPECT_EQ(t.header(), "run,entity.a.position,end,end_step,steps,entity,particle,a.dx,a.speed,wall_s,message\n");
  RunResult r;
  r.index = 0;
  r.end = End::Diverged;
  r.steps = 10;
  r.end_step = 11;
  r.entity = "a";
  r.particle = 3;
  r.message = "step 11: \"x\", y";
  r.fields = {{"a.dx", 0.1}};
  r.wall_seconds = 0.5;
  EXPECT_EQ(t.row(r), "0,\"[1, 2, 3]\",diverged,11,10,a,3,0.10000000000000001,,0.5,\"step 11: \"\"x\"\", y\"\n");
  EXPECT_EQ(t.number(r, "a.dx"), 0.1);
  EXPECT_TRUE(std::isnan(t.number(r, "a.speed")));
  EXPECT_TRUE(std::isnan(t.number(r, "entity")));
  RunResult failed;
  failed.end = End::Failed;
  failed.message = "no";
  EXPECT_EQ(t.row(failed), "0,\"[1, 2, 3]\",failed,,,,,,,0,no\n");
}

}  // namespace
}  // namespace sixmat::sweep
