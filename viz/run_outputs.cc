#include "run_outputs.h"

#include <chrono>
#include <cstdio>

#include "metrics_plots.h"

namespace sixmat::viz {

namespace fs = std::filesystem;

namespace {

/// Frames a run to `last` draws at `every` steps: steps 0, every, ... and a closing one.
std::int64_t frames_for(std::int64_t last, std::int64_t every) {
  return last / every + 1 + (last % every != 0 ? 1 : 0);
}

std::vector<Track> tracks_of(const Simulation& sim, const std::vector<std::vector<Eigen::Vector3d>>& pts) {
  std::vector<Track> out;
  for (std::size_t e = 0; e < pts.size(); ++e) {
    Track t;
    t.name = sim.entities()[e].name;
    t.colour = static_cast<int>(e);
    t.points.resize(3, static_cast<Eigen::Index>(pts[e].size()));
    for (std::size_t k = 0; k < pts[e].size(); ++k) t.points.col(static_cast<Eigen::Index>(k)) = pts[e][k];
    out.push_back(std::move(t));
  }
  return out;
}

std::string thousands(std::int64_t n) { return with_thousands(n); }

}  // namespace

RunRecorder::RunRecorder(const Simulation& sim, RunVisualsSpec spec, const RecorderState* resume,
                         const TerrainContact* contact)
    : spec_(std::move(spec)), contact_(contact) {
  if (!spec_.animation.empty()) {
    const auto ext = spec_.animation.extension();
    if (ext != ".mp4" && ext != ".gif") {
      throw std::invalid_argument(spec_.animation.string() +
                                  ": an animation must end in .mp4 or .gif");
    }
  }
  for (long long every : {spec_.animation_every, spec_.metrics_every, spec_.track_every}) {
    if (every < 1) throw std::invalid_argument("output intervals must be at least 1 step");
  }
  if (spec_.max_frames < 2 || spec_.max_frames > kMaxAnimationFrames) {
    throw std::invalid_argument("max_frames must lie in 2 .. " + std::to_string(kMaxAnimationFrames));
  }
  if (!spec_.metrics.empty()) {
    metrics_ = std::make_unique<MetricsWriter>(
        spec_.metrics, sim, spec_.append_metrics,
        spec_.metrics_long ? MetricsWriter::Layout::Long : MetricsWriter::Layout::Wide);
  }
  track_points_.resize(sim.entities().size());
  track_every_ = spec_.track_every;
  if (resume) {
    if (resume->tracks.size() != track_points_.size()) {
      throw std::invalid_argument("recorded tracks do not match the world's entities");
    }
    track_points_ = resume->tracks;
    last_metrics_ = resume->last_metrics;
    last_track_ = resume->last_track;
    if (resume->track_every > 0) track_every_ = resume->track_every;
    anim_ = resume->animation;
    drawn_step_ = anim_.last_step;
  }
  if (!spec_.animation.empty()) {
    if (anim_.every <= 0) {
      // The cap: the smallest multiple of the interval that keeps the run's
      // frames within max_frames.
      const std::int64_t every = spec_.animation_every;
      std::int64_t k = 1;
      if (spec_.last_step >= 0) {
        // frames_for(last, k every) <= last / (k every) + 2: start just below the answer.
        k = std::max<std::int64_t>(1, spec_.last_step / (every * (spec_.max_frames - 1)));
        while (k > 1 && frames_for(spec_.last_step, (k - 1) * every) <= spec_.max_frames) --k;
        while (frames_for(spec_.last_step, k * every) > spec_.max_frames) ++k;
        if (k > 1) {
          cap_note_ = "animation: " + thousands(frames_for(spec_.last_step, every)) +
                      " frames (one every " + thousands(every) + " steps) would pass max_frames = " +
                      thousands(spec_.max_frames) + "; drawing every " + std::to_string(k) +
                      (k == 2 ? "nd" : k == 3 ? "rd" : "th") + " (every " + thousands(k * every) +
                      " steps), " + thousands(frames_for(spec_.last_step, k * every)) + " frames";
        }
      }
      anim_.every = k * every;
    }
    if (anim_.frames > 0) {
      // A resumed run draws on from the frames before the checkpoint; if
      // they are gone, the animation starts again here.
      const fs::path dir = spec_.animation.parent_path() / (spec_.animation.stem().string() + "_frames");
      std::error_code ec;
      bool all = true;
      for (std::int64_t k = 0; k < anim_.frames && all; ++k) all = fs::is_regular_file(frame_file(dir, static_cast<int>(k)), ec);
      if (!all) {
        resume_note_ = "animation: the " + thousands(anim_.frames) + " frames drawn before step " +
                       thousands(sim.step_count()) + " are gone from " + dir.string() +
                       "; the animation starts at step " + thousands(sim.step_count());
        const std::int64_t every = anim_.every;
        anim_ = {};
        anim_.every = every;
        drawn_step_ = -1;
      }
    }
    if (spec_.last_step >= 0) planned_frames_ = frames_for(spec_.last_step, anim_.every);
    writer_ = std::make_unique<AnimationWriter>(spec_.animation, spec_.animation_options,
                                                static_cast<int>(anim_.frames));
    const PictureSpec& ps = spec_.picture;
    camera_ = std::make_unique<FollowCamera>(ps.camera, ps.fit, ps.width, ps.height, ps.render,
                                             anim_.camera);
  }
  after_step(sim);
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::add_track_points(const Simulation& sim) {
  const auto& entities = sim.entities();
  for (std::size_t e = 0; e < entities.size(); ++e) {
    const ComponentInfo& b = entities[e];
    if (b.count > 0)
      track_points_[e].push_back(sim.positions().middleCols(b.first, b.count).rowwise().mean());
  }
  // Bounded: past kMaxTrackPoints every other point goes and the interval doubles.
  bool long_track = false;
  for (const auto& t : track_points_) long_track = long_track || t.size() > kMaxTrackPoints;
  if (!long_track) return;
  for (auto& t : track_points_) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < t.size(); k += 2) t[n++] = t[k];
    t.resize(n);
  }
  track_every_ *= 2;
}

void RunRecorder::after_step(const Simulation& sim) {
  record(sim);
  draw_due(sim);
}

void RunRecorder::record(const Simulation& sim) {
  const std::int64_t s = sim.step_count();
  if (s % track_every_ == 0 && s != last_track_) {
    add_track_points(sim);
    last_track_ = s;
  }
  if (metrics_ && s % spec_.metrics_every == 0 && s != last_metrics_) {
    metrics_->write(sim, contact_);
    last_metrics_ = s;
  }
  if (writer_ && s % anim_.every == 0 && s != anim_.last_step) frame_due_ = true;
}

bool RunRecorder::draw_due(const Simulation& sim) {
  if (!frame_due_) return false;
  frame_due_ = false;
  draw_frame(sim);
  anim_.last_step = sim.step_count();
  return true;
}

void RunRecorder::draw_frame(const Simulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  const PictureSpec& ps = spec_.picture;
  const std::string title = ps.title.empty() ? entities_title(sim) : ps.title;
  const Scene scene = scene_of_world(sim, title, tracks_of(sim, track_points_));
  const Camera camera = camera_->frame(scene);
  RenderOptions render = ps.render;
  render.steady_legend = true;
  writer_->add(scene, camera, render);
  anim_.camera = camera_->state();
  anim_.frames = writer_->frames();
  drawn_step_ = sim.step_count();
  drawing_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Track> RunRecorder::tracks(const Simulation& sim) const {
  return tracks_of(sim, track_points_);
}

RecorderState RunRecorder::state() const {
  return {track_points_, last_metrics_, last_track_, track_every_, anim_};
}

int RunRecorder::frames_drawn() const { return static_cast<int>(anim_.frames); }

void RunRecorder::record_final(const Simulation& sim, bool with_frame) {
  // The final state always closes the track, the metrics and the animation.
  if (sim.step_count() != last_track_) {
    add_track_points(sim);
    last_track_ = sim.step_count();
  }
  if (metrics_ && sim.step_count() != last_metrics_) {
    metrics_->write(sim, contact_);
    last_metrics_ = sim.step_count();
  }
  frame_due_ = false;
  if (!with_frame) drawn_step_ = sim.step_count();
  if (writer_ && drawn_step_ != sim.step_count()) draw_frame(sim);
}

RunReport RunRecorder::finish(const Simulation& sim, bool interrupted) {
  RunReport report;
  // After a signal the frames not drawn yet are skipped: the run ends with
  // the frames it has (the closing one too would take another drawing).
  record_final(sim, !interrupted);
  const PictureSpec& ps = spec_.picture;
  if (!spec_.image.empty()) {
    write_world_picture(sim, tracks_of(sim, track_points_), spec_.image, ps);
    report.files.push_back(spec_.image);
  }
  if (metrics_) {
    report.files.push_back(spec_.metrics);
    metrics_.reset();  // closes the file
    if (!spec_.plots.empty()) {
      for (const fs::path& p : write_metrics_plots(spec_.metrics, spec_.plots))
        report.files.push_back(p);
    }
  }
  if (writer_) {
    const AnimationResult r = writer_->finish(interrupted, spec_.keep_frames_for_resume);
    if (r.encoded) {
      report.files.push_back(r.output);
      if (interrupted) {
        report.animation_note = "interrupted at step " + thousands(sim.step_count()) + ": " +
                                r.output.string() + " has the " + thousands(r.frames) +
                                " frames drawn so far" +
                                (planned_frames_ > 0 ? " (of " + thousands(planned_frames_) + " planned)" : "");
      }
    } else {
      report.files.push_back(r.frames_dir);
      report.animation_note = r.note;
    }
    writer_.reset();
  }
  return report;
}

}  // namespace sixmat::viz
