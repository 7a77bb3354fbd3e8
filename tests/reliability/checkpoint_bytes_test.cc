// The outputs section reads back as written, its counts are refused before
// anything is allocated for them, and outputs that do not fit the world
// (checked against a real one) are refused. The frames themselves are files
// on disk: the section holds only how many were drawn.
#include <gtest/gtest.h>

#include <cstring>

#include "simulation_of.h"
#include "checkpoint.h"
#include "checkpoint_outputs.h"
#include "world_loader.h"

namespace sixmat::cli {
namespace {

OutputState recorded(int entities, std::int64_t frames) {
  OutputState s;
  s.checkpoint_every = 5;
  s.trajectory = FileMark{"t.xyz", 10, 1, 99};
  viz::RecorderState r;
  r.tracks.assign(static_cast<std::size_t>(entities), {Eigen::Vector3d(1, 2, 3)});
  r.last_metrics = r.last_track = 0;
  r.animation.frames = frames;
  r.animation.last_step = 0;
  s.recorder = r;
  return s;
}

TEST(CheckpointBytes, OutputsReadBackAsWritten) {
  const OutputState s = recorded(1, 1);
  const OutputState back = decode_outputs(encode_outputs(s), "x");
  ASSERT_TRUE(back.trajectory && back.recorder);
  EXPECT_EQ(back.trajectory->name, "t.xyz");
  EXPECT_EQ(back.trajectory->hash, 99u);
  ASSERT_EQ(back.recorder->tracks.size(), 1u);
  EXPECT_EQ(back.recorder->tracks[0][0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(back.recorder->animation.frames, 1);
  EXPECT_EQ(encode_outputs(back), encode_outputs(s));
}

TEST(CheckpointBytes, CountsBeyondTheBytesAreRefusedBeforeAllocation) {
  std::string bytes = encode_outputs(recorded(1, 1));
  // Make every 8 bytes in turn a huge count.
  for (std::size_t k = 0; k + 8 <= bytes.size(); ++k) {
    std::string bad = bytes;
    const std::uint64_t huge = std::uint64_t{1} << 40;
    std::memcpy(bad.data() + k, &huge, 8);
    try {
      decode_outputs(bad, "x");
    } catch (const CheckpointError&) {
    }
  }
  SUCCEED();  // no allocation of 2^40 items, no crash
}

TEST(CheckpointBytes, OutputsThatDoNotFitTheWorldAreRefused) {
  PluginRegistry registry({std::filesystem::path(SIXMAT_BUILD_PLUGIN_DIR)});
  const WorldDefinition def = read_world_text(
      "[simulation]\nsteps = 10\n[[entity]]\nname = \"w\"\nplugin = \"inchworm\"\n"
      "[output]\ntrajectory = \"t.xyz\"\nanimation = \"a.gif\"\nevery = 5\n",
      "w.toml", registry);
  const Simulation sim = sixmat::testing::simulation_of(build_world(def));
  EXPECT_NO_THROW(check_outputs(recorded(1, 1), sim, def.output, 5, "c"));
  EXPECT_THROW(check_outputs(recorded(2, 1), sim, def.output, 5, "c"), CheckpointError);
  EXPECT_THROW(check_outputs(recorded(1, 1000), sim, def.output, 5, "c"), CheckpointError);
  OutputState later = recorded(1, 1);
  later.recorder->animation.last_step = 6;  // beyond the checkpoint's step
  EXPECT_THROW(check_outputs(later, sim, def.output, 5, "c"), CheckpointError);
  OutputState renamed = recorded(1, 1);
  renamed.trajectory->name = "../elsewhere.xyz";
  EXPECT_THROW(check_outputs(renamed, sim, def.output, 5, "c"), CheckpointError);
}

// A program with no outputs of its own (the Python module) writes none:
// accepted, and a resume starts fresh outputs.
TEST(CheckpointBytes, NoOutputsAtAllIsAcceptedAsFresh) {
  const OutputState s = decode_outputs("", "p");
  EXPECT_TRUE(s.none);
  EXPECT_FALSE(s.trajectory || s.metrics || s.recorder);
}

// The run's --out is kept as a hint only when it is a relative folder name
// within the run's folder; a section written before the hint reads back with none.
TEST(CheckpointBytes, OutputFolderHintReadsBackAndTheOldFormatStillReads) {
  OutputState s = recorded(1, 1);
  const std::string before = encode_outputs(s);  // no hint: the format as it was
  s.out_hint = "runs/o";
  const std::string with = encode_outputs(s);
  EXPECT_EQ(decode_outputs(with, "x").out_hint, "runs/o");
  ASSERT_GT(with.size(), before.size());
  EXPECT_EQ(with.compare(0, before.size(), before), 0);  // appended, nothing else moved
  const OutputState old = decode_outputs(before, "x");
  EXPECT_EQ(old.out_hint, "");
  ASSERT_TRUE(old.trajectory);
  EXPECT_EQ(old.trajectory->name, "t.xyz");

  EXPECT_EQ(out_hint_of("o"), "o");
  EXPECT_EQ(out_hint_of("./a/b"), "./a/b");
  EXPECT_EQ(out_hint_of(""), "");
  EXPECT_EQ(out_hint_of("/tmp/o"), "");
  EXPECT_EQ(out_hint_of("../o"), "");
  EXPECT_EQ(out_hint_of("a/../../o"), "");
  EXPECT_EQ(out_hint_of("a\nb"), "");
  EXPECT_EQ(out_hint_of(std::string(2000, 'a')), "");
  // Read back as untrusted: a hint the writer would never keep is refused.
  for (const std::string& bad : std::vector<std::string>{"/etc", "../up", std::string(2000, 'a'), "x\033[2J"}) {
    OutputState hostile = recorded(1, 1);
    hostile.out_hint = bad;
    EXPECT_THROW(decode_outputs(encode_outputs(hostile), "x"), CheckpointError) << bad;
  }
}

TEST(CheckpointBytes, MethodSectionReadsBack) {
  Checkpoint ck;
  ck.world_text = "x";
  ck.method = Method::RK4;
  ck.substeps = 4;
  const Checkpoint back = decode_checkpoint(encode_checkpoint(ck), "m");
  EXPECT_EQ(back.method, Method::RK4);
  EXPECT_EQ(back.substeps, 4);
}

}  // namespace
}  // namespace sixmat::cli
