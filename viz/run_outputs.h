// The visual outputs of `sixmat run` in one object the run loop feeds:
// metrics rows every K steps, tracks, animation frames, and at the end the
// picture, the animation and the metrics plots.
//
//   RunRecorder rec(world, spec);              // after the world is built
//   for (...) { step(world); rec.after_step(world); }
//   RunReport report = rec.finish(world);      // writes image / animation / plots
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "animation.h"
#include "metrics_writer.h"
#include "picture_of_world.h"

namespace sixmat::viz {

struct RunVisualsSpec {
  std::filesystem::path image;      // PNG of the final state ("" = none)
  std::filesystem::path animation;  // .mp4 or .gif ("" = none)
  long long animation_every = 100;  // steps between animation frames
  std::filesystem::path metrics;    // metrics CSV ("" = none)
  long long metrics_every = 100;    // steps between metrics rows
  std::filesystem::path
      plots;  // prefix for <prefix>_progress.png, _speed.png ("" = none; needs metrics)
  long long track_every = 100;  // steps between track points
  PictureSpec picture;          // camera, size, options for the image and the animation
  AnimationOptions animation_options;
  bool append_metrics = false;  // a resumed run: add rows to the existing metrics file
};

/// What finish() wrote.
struct RunReport {
  std::vector<std::filesystem::path> files;  // pictures, plots, metrics, animation
  std::string animation_note;                // ffmpeg's absence and the command to run, if any
};

/// One recorded animation frame.
struct RecordedFrame {
  std::int64_t step = 0;
  Eigen::Matrix3Xd moving;  // moving particles (3 x moving)
  std::vector<OverlayLine> overlays;
  std::vector<std::size_t> track_length;  // track points per entity at this frame
};

/// What a recorder holds in memory, for checkpoints (docs/checkpoints.md).
struct RecorderState {
  std::vector<std::vector<Eigen::Vector3d>> tracks;  // by entity
  std::vector<RecordedFrame> frames;
  std::int64_t last_metrics = -1, last_track = -1;
};

class RunRecorder {
 public:
  /// Opens the metrics file and records the initial state (step 0 row, first
  /// track point and frame). Throws std::runtime_error naming a file it cannot write.
  /// With `resume`, carries on from that state instead: the metrics file is
  /// appended to (the caller has cut it back to the checkpoint's length).
  RunRecorder(const World& world, RunVisualsSpec spec, const RecorderState* resume = nullptr);
  ~RunRecorder();

  /// Call after every step; records what is due at world.step_count.
  void after_step(const World& world);
  /// Records the final state if not yet recorded, then writes the picture,
  /// the animation and the plots. Throws NothingToDraw or std::runtime_error.
  RunReport finish(const World& world);
  /// The entities' tracks recorded so far.
  std::vector<Track> tracks(const World& world) const;
  /// Everything recorded so far (before finish()).
  RecorderState state() const { return {track_points_, frames_, last_metrics_, last_track_}; }

 private:
  using Frame = RecordedFrame;
  void record_frame(const World& world);

  RunVisualsSpec spec_;
  std::unique_ptr<MetricsWriter> metrics_;
  std::vector<std::vector<Eigen::Vector3d>> track_points_;  // by entity
  std::vector<Frame> frames_;
  std::int64_t last_metrics_ = -1, last_track_ = -1;
};

}  // namespace sixmat::viz
