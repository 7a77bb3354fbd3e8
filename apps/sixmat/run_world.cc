// The loop of a run, shared by `sixmat run` and `sixmat resume`: step with
// progress on a terminal, write the outputs and checkpoints, print the
// summary (run_world.h).
#include "run_world.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <new>
#include <optional>

#include "interrupt.h"
#include "output_checks.h"
#include "output_timer.h"
#include "run_outputs.h"
#include "run_preflight.h"
#include "run_summary.h"
#include "checkpoint_bytes.h"
#include "sixmat/trajectory_writer.h"
#include "viewer_adapter.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

using Clock = std::chrono::steady_clock;

class Progress {
 public:
  Progress(bool enabled, std::int64_t total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  /// `frames`: animation frames drawn and planned (planned < 0: no animation).
  void update(std::int64_t done, int frames = 0, std::int64_t planned = -1, bool force = false) {
    if (!enabled_ || (!force && (done & 63) != 0)) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? done / s : 0;
    char frames_text[64] = "";
    if (planned > 0) std::snprintf(frames_text, sizeof frames_text, "  frame %d/%lld", frames, static_cast<long long>(planned));
    std::fprintf(stderr, "\rstep %lld/%lld%s  %.0f steps/s  %.0f s left   ", static_cast<long long>(done),
                 static_cast<long long>(total_), frames_text, rate, rate > 0 ? (total_ - done) / rate : 0.0);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\r%60s\r", "");
  }

 private:
  bool enabled_;
  std::int64_t total_;
  Clock::time_point start_, last_{};
};

// Checkpoints of one run, with the run's own outputs section.
class Checkpointer {
 public:
  explicit Checkpointer(const RunPlan& plan) : plan_(plan) {}

  void write(const Simulation& sim, OutputState out) {
    out.checkpoint_every = plan_.checkpoint_every;
    const std::string outputs = encode_outputs(out);
    SignalsHeld held;  // a second signal waits for the rename: no stray temporary file
    sim.checkpoint(plan_.checkpoint_file, outputs, plan_.target_step);
  }

 private:
  const RunPlan& plan_;
};

// A divergence of an entity that had left the terrain before is, first of
// all, that: "entity 'roller' left the terrain at step 1,150; then during step ...".
std::string divergence_text(const Simulation& sim, const viz::TerrainContact& contact, const SimulationError& e) {
  const std::vector<ComponentInfo>& entities = sim.entities();
  for (std::size_t k = 0; k < entities.size() && contact.has_terrain(); ++k) {
    if (entities[k].name != e.entity()) continue;
    const viz::EntityContact& c = contact.entity(k);
    if (c.on || !c.ever_on || c.left_step < 0) break;
    return "entity '" + e.entity() + "' left the terrain at step " + viz::with_thousands(c.left_step) + "; then " +
           e.what();
  }
  return e.what();
}

}  // namespace

int run_world(Simulation& sim, const RunPlan& plan, const ResumePoint* resume) {
  const std::string& file = plan.file;
  const bool quiet = plan.quiet;
  const OutputDef& out = sim.outputs();
  std::unique_ptr<TrajectoryWriter> trajectory;
  std::unique_ptr<viz::RunRecorder> recorder;
  std::unique_ptr<viz::ViewerRecorder> viewer;
  // On the terrain or not, for the metrics and the summary; a resumed run
  // goes on from the checkpoint's.
  viz::TerrainContact contact(sim, resume && !resume->outputs.contact.empty() ? &resume->outputs.contact : nullptr);
  std::unique_ptr<Checkpointer> checkpointer;
  std::unique_ptr<GrowingFile> trajectory_file, metrics_file;  // their hashes, for checkpoints
  warn_about_threads(sim);
  warn_without_terrain(sim, file);
  if (!resume && sim.auto_method()) {
    // Measured on fresh copies of the world before the run (Simulation::choose_method),
    // over the world's [simulation] steps, not --steps: a run split in two
    // chooses as the whole run does, and the checkpoint keeps the choice.
    try {
      const std::string report = sim.choose_method();
      if (!quiet) std::fprintf(stderr, "%s\n", report.c_str());
    } catch (const InputError& e) {
      print_input_error(e);
      return kBadInput;
    } catch (const SimulationError& e) {
      std::fprintf(stderr, "sixmat: runtime failure: method auto: %s\n", e.what());
      return kRuntimeFailure;
    }
  }
  Preflight pre;
  try {
    pre = preflight(sim, plan, resume);
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const std::runtime_error& e) {  // OutputPathError, LockError, CheckpointError
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  }
  const std::unique_ptr<OutputFolder>& folder = pre.folder;
  const bool continue_files = resume && pre.continuation == Continuation::Continue;
  if (resume && !continue_files && !quiet && (resume->outputs.trajectory || resume->outputs.metrics)) {
    std::fprintf(stderr, "sixmat: note: %s holds none of the files %s continues: fresh ones start at step %lld\n",
                 folder->path().c_str(), plan.resumed_from.c_str(), static_cast<long long>(sim.step_count()));
  }
  if (resume && sim.step_count() >= plan.target_step) {
    // A finished run: its outputs already hold everything; cutting them back
    // and closing them again could only lose the closing frame and row.
    if (!quiet) {
      std::fprintf(stderr, "sixmat: nothing to do: %s is at step %lld, where the run ends; its outputs are left as they are\n",
                   plan.resumed_from.c_str(), static_cast<long long>(sim.step_count()));
    }
    if (!plan.dump_file.empty()) {
      try {
        write_file_atomically(plan.dump_file, sim.state_csv());
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "sixmat: error: %s\n", e.what());
        return kRuntimeFailure;
      }
    }
    return kOk;
  }
  bool initial_frame = !continue_files;
  try {
    if (continue_files) cut_files(*folder, resume->outputs);
    if (!out.trajectory.empty()) {
      const FileMark* mark = continue_files && resume->outputs.trajectory ? &*resume->outputs.trajectory : nullptr;
      const int frames = mark ? static_cast<int>(mark->count) : 0;
      initial_frame = frames == 0;
      trajectory = std::make_unique<TrajectoryWriter>(folder->open_for_writing(out.trajectory, mark != nullptr),
                                                      folder->join(out.trajectory),
                                                      TrajectoryOptions{out.terrain_every_frame, out.trajectory_float32},
                                                      frames);
      if (!plan.checkpoint_file.empty()) {
        trajectory_file = mark ? std::make_unique<GrowingFile>(*folder, out.trajectory, mark->bytes, mark->hash)
                               : std::make_unique<GrowingFile>(*folder, out.trajectory);
      }
    }
    if (!out.image.empty() || !out.animation.empty() || !out.metrics.empty()) {
      viz::RunVisualsSpec vs;
      auto path = [&](const std::string& p) { return p.empty() ? std::filesystem::path() : folder->join(p); };
      vs.image = path(out.image);
      vs.animation = path(out.animation);
      vs.metrics = path(out.metrics);
      vs.plots = path(out.plots);
      vs.metrics_long = out.metrics_long;
      vs.animation_every = vs.metrics_every = vs.track_every = out.every;
      vs.max_frames = out.max_frames;
      vs.last_step = plan.target_step;
      vs.animation_options.keep_frames = out.keep_frames;
      vs.animation_options.stop_requested = [] { return interrupt_requested(); };
      vs.animation_options.on_encoder = [](int pid) { set_encoder_pid(pid); };
      // A resumed run draws on from the frames of the run it continues.
      vs.keep_frames_for_resume = !plan.checkpoint_file.empty();
      vs.picture.camera.view = out.view;
      vs.picture.width = static_cast<int>(out.image_size[0]);
      vs.picture.height = static_cast<int>(out.image_size[1]);
      std::optional<viz::RecorderState> resumed;
      if (resume && resume->outputs.recorder) {
        resumed = *resume->outputs.recorder;
        // Fresh files in another folder: the tracks go on, the animation starts anew.
        if (!continue_files) resumed->animation = {};
      }
      const viz::RecorderState* state = resumed ? &*resumed : nullptr;
      const FileMark* mark = continue_files && state && resume->outputs.metrics ? &*resume->outputs.metrics : nullptr;
      vs.append_metrics = mark != nullptr;
      recorder = std::make_unique<viz::RunRecorder>(sim, vs, state, &contact);
      if (!quiet && !recorder->cap_note().empty()) std::fprintf(stderr, "%s\n", recorder->cap_note().c_str());
      if (!recorder->resume_note().empty()) std::fprintf(stderr, "sixmat: warning: %s\n", recorder->resume_note().c_str());
      if (!out.metrics.empty() && !plan.checkpoint_file.empty()) {
        metrics_file = mark ? std::make_unique<GrowingFile>(*folder, out.metrics, mark->bytes, mark->hash)
                            : std::make_unique<GrowingFile>(*folder, out.metrics);
      }
    }
    if (!out.viewer.empty()) {
      // A resumed run's page holds the frames from the resume on.
      viewer = std::make_unique<viz::ViewerRecorder>(
          sim, folder->join(out.viewer), out.every, viz::entities_title(sim));
    }
    if (!plan.checkpoint_file.empty()) checkpointer = std::make_unique<Checkpointer>(plan);
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const OutputPathError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s: %s\n", file.c_str(), e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  const std::int64_t first_step = sim.step_count();
  const std::int64_t steps = plan.target_step - first_step;
  const std::int64_t every = out.every;
  const auto start_centroids = resume ? resume->start_centroids : entity_centroids(sim);
  Progress progress(!quiet && ::isatty(STDERR_FILENO), steps);
  const auto t0 = Clock::now();
  const double drawn_before = recorder ? recorder->drawing_seconds() : 0.0;  // step 0's frame
  int status = kOk;
  auto save_checkpoint = [&] {
    OutputState state;
    if (trajectory_file) state.trajectory = trajectory_file->mark(trajectory->frames());
    if (recorder) state.recorder = recorder->state();
    if (metrics_file) state.metrics = metrics_file->mark(0);
    state.contact = contact.state();
    state.out_hint = plan.out_hint;
    checkpointer->write(sim, std::move(state));
  };
  install_interrupt_handlers();
  try {
    if (trajectory && initial_frame) {
      SignalsHeld held;
      trajectory->write_frame(sim);
    }
    if (checkpointer && steps == 0) save_checkpoint();
    for (std::int64_t s = 0; s < steps; ++s) {
      sim.step();
      contact.update(sim);
      const bool stop = interrupt_requested();
      const bool last = s + 1 == steps;
      const bool on_schedule = sim.step_count() % every == 0;
      if (trajectory && on_schedule) {
        OutputTimer t(sim);
        SignalsHeld held;
        trajectory->write_frame(sim);
      }
      if (recorder) {
        OutputTimer t(sim, sim.step_count() % OutputTimer::kSampleEvery == 0,
                      static_cast<double>(OutputTimer::kSampleEvery));
        // Metrics rows are due with the frames: held like them, so that a
        // second signal cannot cut one write's rows (and costs nothing between).
        std::optional<SignalsHeld> held;
        if (on_schedule) held.emplace();
        recorder->record(sim);
      }
      if (viewer && on_schedule) {
        OutputTimer t(sim);
        viewer->after_step(sim);
      }
      // Animation frames are drawn as they come (onto disk, never kept),
      // outside the profile and the steps/s: they are the outputs' time.
      const bool drew = recorder && recorder->draw_due(sim);
      // The checkpoint records the outputs as the schedule has them, before
      // the closing frame a stop or the end adds: a resumed run cuts that
      // frame off again and goes on as if it had never stopped.
      if (checkpointer && (stop || last ||
                           (plan.checkpoint_every > 0 && sim.step_count() % plan.checkpoint_every == 0))) {
        OutputTimer t(sim);
        save_checkpoint();
      }
      if (trajectory && !on_schedule && (last || stop)) {
        OutputTimer t(sim);
        SignalsHeld held;
        trajectory->write_frame(sim);
      }
      if (stop) {
        progress.finish();
        std::fprintf(stderr, "sixmat: interrupted after step %lld; outputs flushed%s\n",
                     static_cast<long long>(sim.step_count()),
                     checkpointer ? ("; checkpoint " + plan.checkpoint_file.string()).c_str() : "");
        status = kInterrupted;
        break;
      }
      if (recorder)
        progress.update(s + 1, recorder->frames_drawn(), recorder->frames_planned(), drew);
      else
        progress.update(s + 1);
    }
  } catch (const SimulationError& e) {
    progress.finish();
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", divergence_text(sim, contact, e).c_str());
    status = kRuntimeFailure;
  } catch (const std::bad_alloc&) {
    progress.finish();
    std::fprintf(stderr, "sixmat: runtime failure: out of memory after step %lld\n",
                 static_cast<long long>(sim.step_count()));
    status = kRuntimeFailure;
  } catch (const std::runtime_error& e) {
    progress.finish();
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    status = kRuntimeFailure;
  }
  progress.finish();
  const double drawing = recorder ? recorder->drawing_seconds() - drawn_before : 0.0;
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count() - drawing;
  if (recorder) {
    // Pictures of whatever was reached, also after a runtime failure. After
    // an interrupt this takes seconds: the frames are on disk already, the
    // encode is quick and cut short if it is not.
    try {
      // After a signal, frames not drawn yet are skipped (finish says what
      // the animation holds in one line).
      const bool stopped = status == kInterrupted || interrupt_requested();
      {
        SignalsHeld held;  // the closing metrics row is written whole
        recorder->record_final(sim, !stopped);
      }
      if (!quiet && !stopped && recorder->frames_drawn() > 0 && ::isatty(STDERR_FILENO)) {
        std::fprintf(stderr, "encoding %d frames (%.1f s of drawing during the run)...\r", recorder->frames_drawn(),
                     recorder->drawing_seconds());
      }
      const viz::RunReport report = recorder->finish(sim, stopped);
      if (!quiet) {
        if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\r%80s\r", "");
        for (const auto& f : report.files) std::fprintf(stderr, "wrote %s\n", f.c_str());
      }
      // One line, also with --quiet: what happened to the animation.
      if (!report.animation_note.empty()) std::fprintf(stderr, "%s\n", report.animation_note.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      if (status == kOk) status = kRuntimeFailure;
    }
  }
  if (viewer) {
    // Like the pictures: whatever was reached, also after a failure or an interrupt.
    try {
      const std::filesystem::path page = viewer->finish(sim);
      if (!quiet)
        std::fprintf(stderr, "wrote %s (browser viewer, %zu frames)\n", page.c_str(),
                     viewer->data().frames.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      if (status == kOk) status = kRuntimeFailure;
    }
  }
  if (!quiet && trajectory) {
    std::fprintf(stderr, "wrote %s\n", (plan.out_dir / out.trajectory).c_str());
    if (trajectory->wrote_terrain_file()) std::fprintf(stderr, "wrote %s\n", trajectory->terrain_file().c_str());
  }
  if (status == kOk && !plan.dump_file.empty()) {
    try {
      write_file_atomically(plan.dump_file, sim.state_csv());
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      status = kRuntimeFailure;
    }
  }
  if (!quiet) {
    std::fputs(run_summary(sim, file, start_centroids, sim.figures().profiled_steps, seconds, sim.threads(), &contact,
                           plan.per_entity)
                   .c_str(),
               stdout);
    if (recorder && recorder->frames_drawn() > 0)
      std::printf("animation: %d frames drawn in %.2f s (not in the steps/s above)\n", recorder->frames_drawn(),
                  recorder->drawing_seconds());
  }
  return status;
}

}  // namespace sixmat::cli
