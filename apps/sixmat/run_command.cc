// `sixmat run WORLD.toml`: load, step with progress on a terminal, write the
// outputs, print the summary.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "interrupt.h"
#include "method_choice.h"
#include "run_outputs.h"
#include "run_summary.h"
#include "step.h"
#include "trajectory_writer.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

const char* kRunHelp =
    "usage: sixmat run WORLD.toml [options]\n"
    "\n"
    "Simulates the world and prints a summary: steps/s, how much of the scene\n"
    "was computed, and per entity its displacement and progress along the\n"
    "terrain. Exit 0 on success, 1 on a runtime failure (e.g. divergence: the\n"
    "message names entity, particle and step), 2 on bad input.\n"
    "\n"
    "  --steps N           steps to run (default: [simulation] steps)\n"
    "  --threads K         threads (0 = all cores; default: [simulation] threads)\n"
    "  --out DIR           folder for the world's outputs (default: .)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --dump-state FILE   write the final state of every moving particle as CSV\n"
    "                      (index,entity,local,x,y,z,vx,vy,vz,mx,my,mz; %.17g)\n"
    "  --allow-any-path    let output paths be absolute or contain '..'\n"
    "  --quiet             no progress and no summary\n";

using Clock = std::chrono::steady_clock;

class Progress {
 public:
  Progress(bool enabled, std::int64_t total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  void update(std::int64_t done) {
    if (!enabled_ || (done & 63) != 0) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? done / s : 0;
    std::fprintf(stderr, "\rstep %lld/%lld  %.0f steps/s  %.0f s left   ", static_cast<long long>(done),
                 static_cast<long long>(total_), rate, rate > 0 ? (total_ - done) / rate : 0.0);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\r%60s\r", "");
  }

 private:
  bool enabled_;
  std::int64_t total_;
  Clock::time_point start_, last_{};
};

}  // namespace

int run_command(const std::vector<std::string>& argv) {
  Args args(argv, {"steps", "threads", "out", "plugin-path", "dump-state"}, {"quiet", "help", "allow-any-path"});
  if (args.flag("help")) {
    std::fputs(kRunHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  const std::string file = args.positionals()[0];
  const bool quiet = args.flag("quiet"), allow_any = args.flag("allow-any-path");
  const auto steps_opt = args.integer("steps", 0, kMaxSteps);
  const auto threads_opt = args.integer("threads", 0, 1024);
  const std::filesystem::path out_dir = args.value("out").value_or(".");

  LoadedWorld lw;
  std::unique_ptr<TrajectoryWriter> trajectory;
  std::unique_ptr<viz::RunRecorder> recorder;
  std::filesystem::path dump_file;
  try {
    lw = load_world(args, file);
    const OutputDef& out = lw.definition.output;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw InputError({out_dir.string() + ": cannot create the output folder: " + ec.message()});
    if (auto d = args.value("dump-state")) dump_file = *d;  // the user's own path, as given
    if (!out.trajectory.empty()) {
      trajectory = std::make_unique<TrajectoryWriter>(output_path(out_dir, out.trajectory, allow_any),
                                                      out.terrain_every_frame);
    }
    if (!out.image.empty() || !out.animation.empty() || !out.metrics.empty()) {
      viz::RunVisualsSpec vs;
      auto path = [&](const std::string& p) {
        return p.empty() ? std::filesystem::path() : output_path(out_dir, p, allow_any);
      };
      vs.image = path(out.image);
      vs.animation = path(out.animation);
      vs.metrics = path(out.metrics);
      vs.plots = path(out.plots);
      vs.animation_every = vs.metrics_every = vs.track_every = out.every;
      vs.picture.camera.view = out.view;
      vs.picture.width = static_cast<int>(out.image_size[0]);
      vs.picture.height = static_cast<int>(out.image_size[1]);
      recorder = std::make_unique<viz::RunRecorder>(*lw.world, vs);
    }
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s: %s\n", file.c_str(), e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  World& world = *lw.world;
  const std::int64_t steps = steps_opt.value_or(lw.definition.simulation.steps);
  if (lw.definition.simulation.method == "auto") {
    // Measured on fresh copies of the world before the run (method_choice.h).
    try {
      const MethodChoice choice = choose_method(lw.definition, lw.definition.simulation.tolerance, steps);
      world.settings.method = choice.method;
      world.settings.substeps = choice.substeps;
      if (!quiet) std::fprintf(stderr, "%s\n", choice.report.c_str());
    } catch (const InputError& e) {
      print_input_error(e);
      return kBadInput;
    } catch (const SimulationError& e) {
      std::fprintf(stderr, "sixmat: runtime failure: method auto: %s\n", e.what());
      return kRuntimeFailure;
    }
  }
  const int threads = static_cast<int>(threads_opt.value_or(lw.definition.simulation.threads));
  world.set_threads(threads);
  const std::int64_t every = lw.definition.output.every;
  const auto start_centroids = entity_centroids(world);
  Progress progress(!quiet && ::isatty(STDERR_FILENO), steps);
  const auto t0 = Clock::now();
  int status = kOk;
  install_interrupt_handlers();
  try {
    if (trajectory) {
      SignalsHeld held;
      trajectory->write_frame(world);
    }
    for (std::int64_t s = 0; s < steps; ++s) {
      step(world);
      const bool stop = interrupt_requested();
      if (trajectory && (world.step_count % every == 0 || s + 1 == steps || stop)) {
        PhaseTimer t(world.profile, Phase::Output);
        SignalsHeld held;
        trajectory->write_frame(world);
      }
      if (stop) {
        progress.finish();
        std::fprintf(stderr, "sixmat: interrupted after step %lld; outputs flushed\n",
                     static_cast<long long>(world.step_count));
        status = kInterrupted;
        break;
      }
      if (recorder) {
        PhaseTimer t(world.profile, Phase::Output, world.step_count % kProfileEvery == 0,
                     static_cast<double>(kProfileEvery));
        recorder->after_step(world);
      }
      progress.update(s + 1);
    }
  } catch (const SimulationError& e) {
    progress.finish();
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    status = kRuntimeFailure;
  } catch (const std::runtime_error& e) {
    progress.finish();
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    status = kRuntimeFailure;
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (recorder) {
    // Pictures of whatever was reached, also after a runtime failure.
    try {
      const viz::RunReport report = recorder->finish(world);
      if (!quiet) {
        for (const auto& f : report.files) std::fprintf(stderr, "wrote %s\n", f.c_str());
        if (!report.animation_note.empty()) std::fprintf(stderr, "%s\n", report.animation_note.c_str());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      if (status == kOk) status = kRuntimeFailure;
    }
  }
  if (status == kOk && !dump_file.empty()) {
    try {
      write_file_atomically(dump_file, state_csv(world));
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      status = kRuntimeFailure;
    }
  }
  if (!quiet) {
    std::fputs(run_summary(world, file, start_centroids, world.profile.steps, seconds, world.pool().size()).c_str(),
               stdout);
  }
  return status;
}

}  // namespace sixmat::cli
