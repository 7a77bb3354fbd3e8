// viz/viewer_adapter.h: viewer data from a World (parts, entities, terrain,
// overlays), the recorder `sixmat run` feeds, and trajectories read back.
#include "simulation_of.h"
#include "viewer_adapter.h"

#include <cstring>

#include "sixmat/trajectory_writer.h"
#include "viz_test_util.h"

namespace sixmat::viz {
namespace {

using test::ScratchDir;

TEST(ViewerAdapter, WorldGivesPartsEntitiesTerrainAndOverlays) {
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  viewer::ViewerData d = viewer_data_of_world(sim, "snake");
  ASSERT_EQ(d.moving_count(), sim.moving());
  EXPECT_EQ(d.static_count(), sim.particles() - sim.moving());
  ASSERT_EQ(d.entities.size(), 1u);
  EXPECT_EQ(d.entities[0].name, "snake");
  std::vector<std::string> parts;
  for (const auto& p : d.parts) parts.push_back(p.name);
  EXPECT_EQ(parts, (std::vector<std::string>{"snake: demo_body", "snake: demo_head", "terrain"}));
  EXPECT_EQ(d.moving_part.back(), 1);  // the head
  for (int e : d.moving_entity) EXPECT_EQ(e, 0);
  EXPECT_EQ(d.static_positions[1], 2.0f);  // the flat grid at y = 2
  sim.step(3);
  add_viewer_frame(d, sim);
  ASSERT_EQ(d.frames.size(), 1u);
  EXPECT_EQ(d.frames[0].step, 3);
  EXPECT_DOUBLE_EQ(d.frames[0].time, 3 * sim.time_step());
  EXPECT_EQ(d.frames[0].moving[0], static_cast<float>(sim.positions()(0, 0)));
  ASSERT_EQ(d.frames[0].overlays.size(), 2u);
  EXPECT_TRUE(d.frames[0].overlays[0].hit);
  EXPECT_FALSE(d.frames[0].overlays[1].hit);
  EXPECT_EQ(d.frames[0].overlays[0].to[0], 15.0f);
  EXPECT_NO_THROW(viewer::check_viewer_data(d));
}

TEST(ViewerAdapter, RecorderKeepsTheScheduleAndTheFinalState) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  ViewerRecorder rec(sim, dir / "run.html", 10, "t");
  for (int s = 0; s < 25; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  const auto file = rec.finish(sim);
  std::vector<std::int64_t> steps;
  for (const auto& f : rec.data().frames) steps.push_back(f.step);
  EXPECT_EQ(steps, (std::vector<std::int64_t>{0, 10, 20, 25}));
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_GT(std::filesystem::file_size(file), 800000u);  // three.js is inlined
}

TEST(ViewerAdapter, RecorderThinsFramesPastItsLimit) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  ViewerRecorder rec(sim, dir / "run.html", 1, "t");
  for (std::size_t s = 0; s < ViewerRecorder::kMaxFrames + 10; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  EXPECT_LE(rec.data().frames.size(), ViewerRecorder::kMaxFrames);
  EXPECT_EQ(rec.every(), 2);
  for (const auto& f : rec.data().frames) EXPECT_EQ(f.step % 2, 0);
}

TEST(ViewerAdapter, TrajectoryGivesTheSameFramesAndTheTerrainOnce) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  const auto file = dir / "t.xyz";
  {
    TrajectoryWriter out(file, false);
    for (int f = 0; f < 3; ++f) {
      if (f > 0) sim.step(5);
      out.write_frame(sim);
    }
  }
  const viewer::ViewerData d = viewer_data_of_trajectory(file, "t.xyz");
  ASSERT_EQ(d.frames.size(), 3u);
  EXPECT_EQ(d.frames[2].step, 10);
  EXPECT_EQ(d.moving_count(), sim.moving());
  EXPECT_EQ(d.static_count(), sim.particles() - sim.moving());
  ASSERT_EQ(d.entities.size(), 1u);
  EXPECT_EQ(d.entities[0].name, "snake");
  EXPECT_NEAR(d.frames[2].moving[3 * 19 + 1], sim.positions()(1, 19), 1e-5);
  EXPECT_EQ(d.parts[d.moving_part[19]].name, "snake: demo_head");  // as a picture of the world names it
  EXPECT_EQ(d.parts[d.static_part[0]].name, "terrain");
  EXPECT_TRUE(d.frames[0].overlays.empty());  // a trajectory holds none
}

TEST(ViewerAdapter, TrajectoryWithOtherParticlesInALaterFrameIsRefused) {
  ScratchDir dir;
  const auto file = dir / "bad.xyz";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs(
        "2\nProperties=species:S:1:pos:R:3 step=0\nA 0 0 0\nA 1 0 0\n"
        "1\nProperties=species:S:1:pos:R:3 step=1\nA 0 0 1\n",
        f);
    std::fclose(f);
  }
  EXPECT_THROW(viewer_data_of_trajectory(file, "bad"), viewer::ViewerDataError);
}

TEST(ViewerAdapter, LiveFrameOfWorld) {
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  sim.step(2);
  const std::string m = live_frame_of_world(sim, false);
  ASSERT_EQ(m.size(), 32u + 12u * sim.moving() + 28u * 2);
  std::uint32_t n;
  std::memcpy(&n, m.data() + 4, 4);
  EXPECT_EQ(n, static_cast<std::uint32_t>(sim.moving()));
}

}  // namespace
}  // namespace sixmat::viz
