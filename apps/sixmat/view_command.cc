// `sixmat view TRAJECTORY.xyz | WORLD.toml [-o page.html]`: the browser
// viewer, one self-contained HTML page (docs/pictures.md, "The viewer").
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "cli.h"
#include "interrupt.h"
#include "picture_of_world.h"
#include "viewer_adapter.h"
#include "world_session.h"
#include "xyz_reader.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

namespace {

const char* kViewHelp =
    "usage: sixmat view TRAJECTORY.xyz | WORLD.toml [options]\n"
    "\n"
    "Writes the browser viewer: one self-contained HTML page that opens from disk\n"
    "in a current browser without a network (three.js r%s from Debian's libjs-three\n"
    "inlined). Orbit, pan and zoom with the mouse; play, pause, step, scrub and\n"
    "speed; particles coloured by part with a legend, the terrain drawn once,\n"
    "each entity's track, overlay lines (Roller's beams, green hit, red miss).\n"
    "Press ? in the page for its keys. Positions are float32 in base64: the\n"
    "terrain once, the moving particles per frame.\n"
    "\n"
    "INPUT is one of\n"
    "  TRAJECTORY.xyz   a trajectory written by `sixmat run` (every frame; no overlay lines)\n"
    "  WORLD.toml       a world, simulated here: a frame every --every steps and at the end\n"
    "\n"
    "  -o, --out FILE       the page (default: INPUT's name with .html)\n"
    "  --title TEXT         title (default: the entities' names, or the file's name)\n"
    "  --steps N            with a world: steps to simulate (default [simulation] steps)\n"
    "  --every K            with a world: steps between frames (default [output] every)\n"
    "  --threads K          with a world: threads (default [simulation] threads)\n"
    "  --plugin-path DIR    look for plugins in DIR first (repeatable)\n"
    "  --quiet              no progress on stderr\n"
    "  -h, --help           this text\n";

/// -o and -h as --out and --help (not when they are another option's value).
std::vector<std::string> long_options(const std::vector<std::string>& argv,
                                      const std::vector<std::string>& valued) {
  std::vector<std::string> out;
  bool value_next = false;
  for (const std::string& a : argv) {
    if (!value_next && a == "-o") {
      out.push_back("--out");
      value_next = true;
      continue;
    }
    if (!value_next && a == "-h") {
      out.push_back("--help");
      continue;
    }
    value_next = false;
    if (a.rfind("--", 0) == 0 && a.find('=') == std::string::npos) {
      for (const std::string& v : valued) value_next = value_next || a == "--" + v;
    }
    out.push_back(a);
  }
  return out;
}

class Meter {
 public:
  explicit Meter(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}
  void operator()(const char* what, long long done, long long total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    if (total > 0)
      std::fprintf(stderr, "\r%s %lld/%lld   ", what, done, total);
    else
      std::fprintf(stderr, "\r%s %lld   ", what, done);
  }
  void done() {
    if (enabled_) std::fprintf(stderr, "\r%50s\r", "");
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

void report(const fs::path& out, const viewer::ViewerData& d, bool quiet) {
  if (quiet) return;
  std::error_code ec;
  const auto bytes = fs::file_size(out, ec);
  std::printf("wrote %s (%zu frames, %d moving and %d terrain particles, %.1f MB)\n", out.c_str(),
              d.frames.size(), d.moving_count(), d.static_count(),
              ec ? 0.0 : static_cast<double>(bytes) / 1e6);
}

int view_world(const Args& args, const std::string& file, const fs::path& out, bool quiet) {
  Simulation sim = load_world(args, file);
  if (auto t = args.threads()) sim.set_threads(*t);
  const long long steps = args.integer("steps", 0, kMaxSteps).value_or(sim.planned_steps());
  const long long every = args.integer("every", 1, kMaxSteps).value_or(sim.outputs().every);
  if (sim.auto_method()) {
    const std::string report = sim.choose_method(steps);
    if (!quiet) std::fprintf(stderr, "%s\n", report.c_str());
  }
  viz::ViewerRecorder rec(sim, out, every, args.value("title").value_or(viz::entities_title(sim)));
  Meter meter(!quiet);
  install_interrupt_handlers();
  int status = kOk;
  try {
    for (long long s = 0; s < steps; ++s) {
      sim.step();
      rec.after_step(sim);
      if (interrupt_requested()) {
        meter.done();
        std::fprintf(stderr,
                     "sixmat view: interrupted after step %lld; the page holds the frames so far\n",
                     static_cast<long long>(sim.step_count()));
        status = kInterrupted;
        break;
      }
      if ((s & 15) == 0) meter("step", s + 1, steps);
    }
  } catch (const SimulationError& e) {
    meter.done();
    std::fprintf(stderr, "sixmat: runtime failure: %s (the page holds the frames so far)\n",
                 e.what());
    status = kRuntimeFailure;
  }
  meter.done();
  {
    SignalsHeld held;
    rec.finish(sim);
  }
  report(out, rec.data(), quiet);
  return status;
}

}  // namespace

int view_command(const std::vector<std::string>& argv) {
  const std::vector<std::string> valued = {"out",   "title",   "steps",
                                           "every", "threads", "plugin-path"};
  Args args(long_options(argv, valued), valued, {"help", "quiet"});
  if (args.flag("help")) {
    std::printf(kViewHelp, std::string(viewer::three_js_revision()).c_str());
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one input file (.xyz or .toml)"};
  const fs::path input = args.positionals()[0];
  const std::string ext = input.extension().string();
  const bool quiet = args.flag("quiet");
  fs::path out = args.value("out").value_or("");
  if (out.empty()) out = fs::path(input).replace_extension(".html");
  if (out.extension() != ".html" && out.extension() != ".htm")
    throw UsageError{"--out must end in .html, not '" + out.string() + "'"};
  try {
    if (ext == ".toml") return view_world(args, input.string(), out, quiet);
    if (ext != ".xyz" && ext != ".extxyz")
      throw UsageError{"cannot tell what '" + input.string() + "' is: expected .xyz or .toml"};
    for (const char* o : {"steps", "every", "threads"}) {
      if (args.value(o))
        throw UsageError{std::string("--") + o + " is for a world, not a trajectory"};
    }
    Meter meter(!quiet);
    viewer::ViewerData d = viz::viewer_data_of_trajectory(
        input, args.value("title").value_or(input.filename().string()),
        [&](int frames) { meter("frame", frames, 0); });
    meter.done();
    viewer::write_viewer_page(d, out);
    report(out, d, quiet);
    return kOk;
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const viz::XyzError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const viewer::ViewerDataError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    return kRuntimeFailure;
  } catch (const std::runtime_error& e) {  // OutputPathError (a link or FIFO where the page goes): 2
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return exit_code_of(e);
  }
}

}  // namespace sixmat::cli
