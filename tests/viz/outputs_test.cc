// Metrics CSV, plots, animation frames and the run recorder.
#include <cmath>
#include <fstream>

#include "simulation_of.h"
#include "animation.h"
#include "metrics_plots.h"
#include "metrics_writer.h"
#include "plot.h"
#include "point_labels.h"
#include "run_outputs.h"
#include "viz_test_util.h"

namespace sixmat::viz {
namespace {

using test::Png;
using test::ScratchDir;

TEST(Metrics, MaxBondStretchMatchesABruteForceScan) {
  Simulation sim = sixmat::testing::simulation_of(sixmat::testing::chain_scene(400));
  sim.step(60);
  // ChainEntity bonds every pair closer than 2.5 in p0 (tests/support/scenes.h).
  const auto p = sim.positions();
  const auto p0 = sim.initial_positions();
  double worst = 0;
  for (int i = 0; i < sim.moving(); ++i) {
    for (int j = 0; j < sim.moving(); ++j) {
      const double rest = (p0.col(j) - p0.col(i)).norm();
      if (i != j && rest < 2.5)
        worst = std::max(worst, std::abs((p.col(j) - p.col(i)).norm() - rest));
    }
  }
  EXPECT_GT(worst, 0.0);
  EXPECT_NEAR(sim.max_bond_stretch(0), worst, 1e-12);
}

TEST(Metrics, OneRowPerEntityWithObservableColumns) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  {
    MetricsWriter m(dir / "m.csv", sim);
    m.write(sim);
    sim.step(5);
    m.write(sim);
    EXPECT_EQ(m.rows(), 2);
  }
  std::ifstream in(dir / "m.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "step,time,entity,cx,cy,cz,progress,lateral,progress_unit,on_terrain,left_terrain_step,"
            "max_bond_stretch,phase,w_l");
  const MetricsTable t = read_metrics_csv(dir / "m.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.entity[1], "snake");
  EXPECT_EQ(t.values[t.column("step")][1], 5);
  EXPECT_NEAR(t.values[t.column("time")][1], 0.05, 1e-12);
  const Eigen::Vector3d c = sim.positions().leftCols(sim.moving()).rowwise().mean();
  EXPECT_NEAR(t.values[t.column("cz")][1], c.z(), 1e-8 * std::abs(c.z()));
  EXPECT_TRUE(
      std::isnan(t.values[t.column("progress")][1]));  // PointsTerrain has no progress measure
  EXPECT_EQ(t.values[t.column("phase")][1], 1.0);
  EXPECT_EQ(t.values[t.column("w_l")][1], -1.0);
}

TEST(Plots, LogTicksArePowersOfTenAndFillShortRanges) {
  EXPECT_EQ(log_ticks(1, 1000), (std::vector<double>{1, 10, 100, 1000}));
  EXPECT_EQ(log_ticks(1, 50), (std::vector<double>{1, 2, 5, 10, 20, 50}));
  EXPECT_TRUE(log_ticks(0, 10).empty());
  EXPECT_LE(log_ticks(1e-12, 1e12).size(), 13u);
}

// Two methods' points at one place (paper T/16 and rk4 T/4 on the Roller's
// chart) keep both labels readable; every label stays beside its point.
TEST(Plots, PointLabelsDoNotCoverOneAnother) {
  std::vector<PointLabel> labels = {{300, 200, 30, 10}, {300, 200, 24, 10}, {301, 201, 24, 10},
                                    {340, 190, 24, 10}, {100, 400, 24, 10}};
  const std::vector<LabelBox> boxes = place_point_labels(labels, 6, 3);
  ASSERT_EQ(boxes.size(), labels.size());
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) EXPECT_FALSE(overlaps(boxes[a], boxes[b])) << a << " over " << b;
    const double cx = boxes[a].x + boxes[a].w / 2, cy = boxes[a].y + boxes[a].h / 2;
    EXPECT_LT(std::hypot(cx - labels[a].x, cy - labels[a].y), 60.0) << a;
  }
  // A lone label goes where it always went: upper right of its point.
  const LabelBox lone = place_point_labels({{100, 100, 20, 8}}, 6, 3)[0];
  EXPECT_EQ(lone.x, 106);
  EXPECT_EQ(lone.y, 86);
}

TEST(Plots, LogLogPlotSkipsNonPositiveValuesAndRingsHighlightedPoints) {
  ScratchDir dir;
  Series front{"method", {1e-3, 1e-2, 1e-1, 0, 1}, {1e2, 1e1, 1, 5, -1},
               -1,       Mark::LineAndPoints,      {}, {}};
  LinePlot plain{"Cost against error", "cost", "error", {front}, true, true, "", {}};
  write_line_plot(plain, dir / "plain.png", 500, 300);
  front.highlighted = {0, 2};
  LinePlot ringed = plain;
  ringed.series = {front};
  ringed.highlight_name = "Pareto front";
  write_line_plot(ringed, dir / "ringed.png", 500, 300);
  Png a(dir / "plain.png"), b(dir / "ringed.png");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  int differing = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 500; ++x) differing += (a.pixel(x, y) - b.pixel(x, y)).norm() > 0.1;
  EXPECT_GT(differing, 50);  // rings and their legend row
  LinePlot only_negative = plain;
  only_negative.series = {{"s", {-1, 0}, {1, 2}, -1, Mark::Points, {}, {}}};
  EXPECT_THROW(write_line_plot(only_negative, dir / "n.png"), std::invalid_argument);
}

TEST(Plots, LinePlotAndMetricsPlotsArePictures) {
  ScratchDir dir;
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  LinePlot plot{
      "Test",
      "time",
      "value",
      {{"a", {0, 1, 2}, {0, 1, 4}, -1, Mark::Line, {}, {}}, {"b", {0, 2}, {1, 1}, -1, Mark::Line, {}, {}}},
      false,
      false,
      "",
      {}};
  write_line_plot(plot, dir / "plot.png", 500, 300);
  Png png(dir / "plot.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 500);
  EXPECT_EQ(png.height(), 300);
  EXPECT_THROW(write_line_plot(LinePlot{"Empty", "x", "y", {}, false, false, "", {}}, dir / "e.png"),
               std::invalid_argument);

  Simulation sim = sixmat::testing::simulation_of(test::beam_world());

  {
    MetricsWriter m(dir / "m.csv", sim);
    for (int k = 0; k < 4; ++k, sim.step(10)) m.write(sim);
  }
  const auto files = write_metrics_plots(dir / "m.csv", dir / "run", 600, 400);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], dir / "run_progress.png");
  EXPECT_TRUE(Png(files[0]).ok());
  EXPECT_TRUE(Png(files[1]).ok());
}

TEST(Animation, FramesAreWrittenAndTheEncodeCommandNamesThem) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  const Scene scene = scene_of_world(sim, "anim");
  const Camera cam = Camera::fit(CameraSpec{}, scene_content(scene), 1.0, 320, 200);
  AnimationWriter w(dir / "clip.gif", AnimationOptions{10, true, {}, 3.0, {}});
  for (int k = 0; k < 3; ++k) w.add(scene, cam);
  const AnimationResult r = w.finish();
  EXPECT_EQ(r.frames, 3);
  EXPECT_EQ(r.frames_dir, dir / "clip_frames");
  EXPECT_NE(r.command.find("ffmpeg"), std::string::npos);
  EXPECT_NE(r.command.find((dir / "clip_frames" / "frame_%05d.png").string()), std::string::npos);
  for (int k = 0; k < 3; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    EXPECT_TRUE(Png(r.frames_dir / name).ok()) << name;
  }
  EXPECT_EQ(r.encoded, ffmpeg_available());
  if (r.encoded) {
    EXPECT_TRUE(std::filesystem::exists(dir / "clip.gif"));
  }
  EXPECT_THROW(AnimationWriter(dir / "clip.avi"), std::invalid_argument);
}

TEST(RunRecorder, WritesPictureMetricsPlotsAndFrames) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  RunVisualsSpec spec;
  spec.image = dir / "final.png";
  spec.metrics = dir / "m.csv";
  spec.metrics_every = 10;
  spec.plots = dir / "plots";
  spec.animation = dir / "run.mp4";
  spec.animation_every = 20;
  spec.track_every = 5;
  spec.picture.width = 400;
  spec.picture.height = 300;
  RunRecorder rec(sim, spec);
  for (int s = 0; s < 45; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  const RunReport report = rec.finish(sim);
  EXPECT_TRUE(Png(dir / "final.png").ok());
  EXPECT_EQ(read_metrics_csv(dir / "m.csv").rows(),
            6u);  // steps 0, 10, 20, 30, 40 and the final 45
  EXPECT_TRUE(Png(dir / "plots_progress.png").ok());
  EXPECT_TRUE(Png(dir / "plots_speed.png").ok());
  if (!ffmpeg_available()) {
    EXPECT_TRUE(Png(dir / "run_frames" / "frame_00003.png").ok());  // steps 0, 20, 40, 45
    EXPECT_FALSE(std::filesystem::exists(dir / "run_frames" / "frame_00004.png"));
    EXPECT_NE(report.animation_note.find("ffmpeg"), std::string::npos);
  } else {
    EXPECT_TRUE(std::filesystem::exists(dir / "run.mp4"));
    EXPECT_FALSE(std::filesystem::exists(dir / "run_frames"));  // removed after encoding
  }
  EXPECT_EQ(rec.frames_drawn(), 4);
  EXPECT_EQ(rec.tracks(sim).at(0).points.cols(), 10);  // steps 0, 5, ..., 40 and 45
}

// Frames go to disk as they come (never kept in memory) and the cap holds:
// 201 frames asked with max_frames 20 draws every 11th, 20 frames.
TEST(RunRecorder, FramesAreCappedAndDrawnAsTheyCome) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  RunVisualsSpec spec;
  spec.animation = dir / "capped.mp4";
  spec.animation_every = 1;
  spec.track_every = 1;
  spec.max_frames = 20;
  spec.last_step = 200;
  spec.picture.width = 96;
  spec.picture.height = 64;
  spec.animation_options.keep_frames = true;
  RunRecorder rec(sim, spec);
  EXPECT_NE(rec.cap_note().find("max_frames = 20"), std::string::npos) << rec.cap_note();
  EXPECT_EQ(rec.frames_planned(), 20);
  for (int s = 0; s < 100; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  EXPECT_EQ(rec.frames_drawn(), 10);  // steps 0, 11, ..., 99
  EXPECT_TRUE(Png(dir / "capped_frames" / "frame_00009.png").ok());
  for (int s = 0; s < 100; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  rec.finish(sim);
  EXPECT_EQ(rec.frames_drawn(), 20);  // 0, 11, ..., 198 and the closing 200
  EXPECT_TRUE(Png(dir / "capped_frames" / "frame_00019.png").ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "capped_frames" / "frame_00020.png"));
}

// A track longer than kMaxTrackPoints keeps every other point.
TEST(RunRecorder, TracksStayBounded) {
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  RunVisualsSpec spec;
  spec.track_every = 1;
  spec.image = "";
  RunRecorder rec(sim, spec);
  for (std::size_t s = 0; s < 3 * kMaxTrackPoints; ++s) {
    sim.step(1);
    rec.after_step(sim);
  }
  const auto n = static_cast<std::size_t>(rec.tracks(sim).at(0).points.cols());
  EXPECT_LE(n, kMaxTrackPoints);
  EXPECT_GE(n, kMaxTrackPoints / 2);
  EXPECT_GT(rec.state().track_every, 1);
}

}  // namespace
}  // namespace sixmat::viz
