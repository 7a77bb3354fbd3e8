// The visual outputs of `sixmat run` in one object the run loop feeds:
// metrics rows every K steps, tracks, animation frames (drawn as they come,
// onto disk), and at the end the picture, the animation and the metrics plots.
//
//   RunRecorder rec(sim, spec);              // after the world is built
//   for (...) { sim.step(); rec.after_step(sim); }
//   RunReport report = rec.finish(sim);      // writes image / animation / plots
//
// after_step is record() (tracks, metrics) then draw_due() (the frame due,
// if any): a loop that times its phases calls the two apart.
//
// Memory is bounded: frames go to disk as they are drawn, the number of
// frames is capped (max_frames: when the run would record more, every k-th
// is drawn), and a track longer than kMaxTrackPoints keeps every other
// point (its interval doubles).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "animation.h"
#include "framing.h"
#include "metrics_writer.h"
#include "picture_of_world.h"
#include "terrain_contact.h"

namespace sixmat::viz {

inline constexpr std::size_t kMaxTrackPoints = 4096;
inline constexpr std::int64_t kDefaultMaxFrames = 600;

struct RunVisualsSpec {
  std::filesystem::path image;      // PNG of the final state ("" = none)
  std::filesystem::path animation;  // .mp4 or .gif ("" = none)
  long long animation_every = 100;  // steps between animation frames (before the cap)
  std::int64_t max_frames = kDefaultMaxFrames;  // cap on the animation's frames (2 ..)
  std::int64_t last_step = -1;  // the step the run goes to, for the cap (-1: no cap)
  std::filesystem::path metrics;    // metrics CSV ("" = none)
  long long metrics_every = 100;    // steps between metrics rows
  std::filesystem::path
      plots;  // prefix for <prefix>_progress.png, _speed.png ("" = none; needs metrics)
  long long track_every = 100;  // steps between track points
  PictureSpec picture;          // camera, size, options for the image and the animation
  AnimationOptions animation_options;
  bool keep_frames_for_resume = false;  // a run that writes checkpoints keeps the frames
  bool metrics_long = false;    // metrics_layout = "long" (metrics_writer.h)
  bool append_metrics = false;  // a resumed run: add rows to the existing metrics file
};

/// What finish() wrote.
struct RunReport {
  std::vector<std::filesystem::path> files;  // pictures, plots, metrics, animation
  std::string animation_note;                // one line: the cap, ffmpeg's absence, an interrupt
};

/// Where the animation stands, for checkpoints (docs/checkpoints.md).
struct AnimationState {
  std::int64_t frames = 0;      // frames drawn: frame_00000.png .. frames - 1
  std::int64_t last_step = -1;  // step of the last frame drawn on schedule
  std::int64_t every = 0;       // steps between frames after the cap (0: not yet chosen)
  FollowState camera;           // the following camera's scale (and a fixed camera's centre)
};

/// What a recorder holds in memory, for checkpoints (docs/checkpoints.md).
struct RecorderState {
  std::vector<std::vector<Eigen::Vector3d>> tracks;  // by entity
  std::int64_t last_metrics = -1, last_track = -1;
  std::int64_t track_every = 0;  // steps between track points now (0: the spec's)
  AnimationState animation;
};

class RunRecorder {
 public:
  /// Opens the metrics file and records the initial state (step 0 row, first
  /// track point and frame). Throws std::runtime_error naming a file it cannot write.
  /// With `resume`, carries on from that state instead: the metrics file is
  /// appended to (the caller has cut it back to the checkpoint's length), and
  /// the frames drawn before it are kept, later ones removed. `contact`
  /// (owned by the caller, updated every step) fills the metrics' terrain columns.
  RunRecorder(const Simulation& sim, RunVisualsSpec spec, const RecorderState* resume = nullptr,
              const TerrainContact* contact = nullptr);
  ~RunRecorder();

  /// record() then draw_due().
  void after_step(const Simulation& sim);
  /// Records the tracks and metrics due at sim.step_count() and notes a due frame.
  void record(const Simulation& sim);
  /// Draws the frame record() found due; true when it drew one.
  bool draw_due(const Simulation& sim);
  /// Records the final state (track point, metrics row, animation frame) if
  /// not yet recorded; finish() does it too. Without `with_frame` (after a
  /// signal) no closing frame is drawn.
  void record_final(const Simulation& sim, bool with_frame = true);
  /// Records the final state if not yet recorded, then writes the picture,
  /// the animation and the plots. `interrupted`: a signal stopped the run,
  /// so the encode is quick and cut short if it would take more than
  /// seconds. Throws NothingToDraw or std::runtime_error.
  RunReport finish(const Simulation& sim, bool interrupted = false);
  /// The entities' tracks recorded so far.
  std::vector<Track> tracks(const Simulation& sim) const;
  /// Everything recorded so far (before finish()), as the schedule has it.
  RecorderState state() const;
  /// Frames drawn so far and the frames the run will have (-1: unknown).
  int frames_drawn() const;
  std::int64_t frames_planned() const { return planned_frames_; }
  /// The one line saying the frame cap thinned the frames ("" when not).
  const std::string& cap_note() const { return cap_note_; }
  /// The one line saying a resumed run's earlier frames were missing ("" when not).
  const std::string& resume_note() const { return resume_note_; }
  /// Seconds spent drawing animation frames so far.
  double drawing_seconds() const { return drawing_seconds_; }

 private:
  void add_track_points(const Simulation& sim);
  void draw_frame(const Simulation& sim);

  RunVisualsSpec spec_;
  const TerrainContact* contact_ = nullptr;
  std::unique_ptr<MetricsWriter> metrics_;
  std::vector<std::vector<Eigen::Vector3d>> track_points_;  // by entity
  std::int64_t last_metrics_ = -1, last_track_ = -1;
  std::int64_t track_every_ = 0;
  // Animation.
  std::unique_ptr<AnimationWriter> writer_;
  std::unique_ptr<FollowCamera> camera_;
  AnimationState anim_;
  std::int64_t drawn_step_ = -1;  // step of the last frame drawn, on schedule or closing
  bool frame_due_ = false;
  std::int64_t planned_frames_ = -1;
  std::string cap_note_, resume_note_;
  double drawing_seconds_ = 0.0;
};

}  // namespace sixmat::viz
