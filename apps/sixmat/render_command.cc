// `sixmat render INPUT`: pictures and animations of a saved trajectory (or of
// a world simulated on the spot), plots of a metrics file (docs/pictures.md).
//
// Needs sixmat_viz; until the program links it, this file compiles to nothing.
#if __has_include("trajectory_render.h")
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "cli.h"
#include "interrupt.h"
#include "metrics_plots.h"
#include "render_options.h"
#include "text_fields.h"
#include "run_outputs.h"
#include "trajectory_render.h"
#include "world_session.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

namespace {

const char* kRenderHelp =
    "usage: sixmat render INPUT [options]\n"
    "\n"
    "INPUT is one of\n"
    "  TRAJECTORY.xyz   a trajectory written by `sixmat run` (extended XYZ)\n"
    "  WORLD.toml       a world, simulated here for --steps and drawn as it runs\n"
    "                   (overlay lines such as Roller's beams included)\n"
    "  METRICS.csv      a metrics file: plots of progress and speed against time\n"
    "\n"
    "Writes a PNG picture, or an animation when --out ends in .mp4 (H.264) or\n"
    ".gif (one palette): PNG frames in <name>_frames/, encoded by ffmpeg and\n"
    "removed (without ffmpeg they stay and the command is printed). Particles are\n"
    "shaded balls coloured by part, terrain is muted, each entity's track\n"
    "(centroid path) is drawn over it. The camera frames the entities (--fit).\n"
    "\n"
    "  --out FILE           .png, .mp4 or .gif (default: INPUT's name with .png;\n"
    "                       for METRICS.csv a prefix: <prefix>_progress.png, _speed.png)\n"
    "  --view V             top | side | three_quarter | all (default three_quarter;\n"
    "                       all writes <name>_top.png, <name>_side.png, ...)\n"
    "                       top looks down -y, side along +x; +z is always to the right\n"
    "  --frame N            frame of a picture (default -1: the last; negative counts from the "
    "end)\n"
    "  --frames A:B[:S]     frames of an animation (default 0:-1:1)\n"
    "  --size WxH           picture size in pixels (default 1200x800)\n"
    "  --centre X,Y,Z       point at the picture's centre (default: fitted)\n"
    "  --scale PX           pixels per unit length, 1e-4 to 1e4 (default: fitted)\n"
    "  --zoom F             multiplies the scale, 1e-3 to 1e3 (default 1)\n"
    "  --yaw DEG --pitch DEG  camera orbit angles, overriding the view's\n"
    "  --fit auto|entities|all  what the camera frames: auto (default) the entities,\n"
    "                       with their tracks when those leave them a good part of\n"
    "                       the picture; entities: entities and tracks; all: the\n"
    "                       terrain too. Animations follow the entities (auto,\n"
    "                       entities) or hold one camera on the terrain (all)\n"
    "  --title TEXT         title (default: the input's name)\n"
    "  --fps N              animation frames per second (default 20)\n"
    "  --keep-frames        keep the PNG frames after ffmpeg has encoded them\n"
    "  --max-frames N       at most N animation frames (default 600): beyond, every\n"
    "                       k-th is drawn, said once\n"
    "  --no-terrain --no-track --no-legend --no-annotations   leave those out\n"
    "  --world WORLD.toml   with a trajectory: recompute overlay lines (Roller's beams)\n"
    "                       for each frame through the world's plugins\n"
    "  --steps N            with a world: steps to simulate (default [simulation] steps)\n"
    "  --every K            with a world: steps between animation frames, track points and\n"
    "                       metrics rows (default [output] every)\n"
    "  --metrics FILE.csv   with a world: write the metrics CSV and its plots\n"
    "                       (FILE_progress.png, FILE_speed.png)\n"
    "  --plugin-path DIR    look for plugins in DIR first (repeatable)\n"
    "  --quiet              no progress on stderr\n";

/// Progress on stderr while it is a terminal.
class Meter {
 public:
  Meter(bool enabled, const char* what)
      : enabled_(enabled && ::isatty(STDERR_FILENO)), what_(what) {}
  void operator()(int done, int total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    std::fprintf(stderr, "\r%s %d/%d   ", what_, done, total);
    if (done >= total) std::fprintf(stderr, "\r%40s\r", "");
  }

 private:
  bool enabled_;
  const char* what_;
  std::chrono::steady_clock::time_point last_{};
};

/// Overlay lines of a trajectory frame, recomputed by the world's plugins:
/// the frame's positions and velocities go into the world, React runs once.
class OverlayFromWorld {
 public:
  OverlayFromWorld(const Args& args, const std::string& file) : sim_(load_world(args, file)) {
    for (std::size_t e = 0; e < sim_.entities().size(); ++e) slot_[sim_.entities()[e].name] = e;
  }
  std::vector<OverlayLine> operator()(const viz::XyzReader& reader, const viz::XyzFrame& f) {
    const int moving = sim_.moving();
    Eigen::Matrix3Xd p = sim_.positions().leftCols(moving), v = sim_.velocities().leftCols(moving);
    for (int k = 0; k < f.size(); ++k) {
      const auto it =
          f.entity[k] >= 0 ? slot_.find(reader.entity_names()[f.entity[k]]) : slot_.end();
      if (it == slot_.end()) {
        throw std::invalid_argument("--world " + sim_.file() + " has no entity '" +
                                    (f.entity[k] >= 0 ? reader.entity_names()[f.entity[k]] : "?") +
                                    "' of " + reader.file().string());
      }
      const ComponentInfo& b = sim_.entities()[it->second];
      if (f.local[k] < 0 || f.local[k] >= b.count) {
        throw std::invalid_argument(reader.file().string() + ":" + std::to_string(f.line) +
                                    ": particle " + std::to_string(f.local[k]) + " of '" +
                                    it->first + "' does not exist in --world " +
                                    sim_.file());
      }
      p.col(b.first + f.local[k]) = f.pos.col(k);
      v.col(b.first + f.local[k]) = f.vel.col(k);
    }
    sim_.set_positions(0, p);
    sim_.set_velocities(0, v);
    sim_.react(f.step);
    std::vector<OverlayLine> out;
    for (std::size_t e = 0; e < sim_.entities().size(); ++e) {
      for (OverlayLine& o : sim_.overlays(static_cast<int>(e))) out.push_back(std::move(o));
    }
    return out;
  }

 private:
  Simulation sim_;
  std::map<std::string, std::size_t> slot_;
};

bool is_animation(const fs::path& p) { return p.extension() == ".mp4" || p.extension() == ".gif"; }

int render_world(const Args& args, const std::string& file, const viz::PictureSpec& picture,
                 const std::vector<std::string>& views, const fs::path& out,
                 const viz::AnimationOptions& anim, long long max_frames, bool quiet) {
  Simulation sim = load_world(args, file);
  const long long steps = args.integer("steps", 0, kMaxSteps).value_or(sim.planned_steps());
  const long long every = args.integer("every", 1, kMaxSteps).value_or(sim.outputs().every);
  viz::RunVisualsSpec spec;
  spec.picture = picture;
  spec.animation_options = anim;
  spec.track_every = std::max(1LL, std::min(every, 100LL));
  if (auto m = args.value("metrics")) {
    spec.metrics = *m;
    spec.metrics_every = every;
    spec.plots = spec.metrics.parent_path() / spec.metrics.stem();
  }
  if (is_animation(out)) {
    spec.animation = out;
    spec.animation_every = every;
    spec.max_frames = max_frames;
    spec.last_step = steps;
  }
  viz::TerrainContact contact(sim);
  viz::RunRecorder recorder(sim, spec, nullptr, &contact);
  if (!quiet && !recorder.cap_note().empty()) std::fprintf(stderr, "%s\n", recorder.cap_note().c_str());
  Meter meter(!quiet, "step");
  install_interrupt_handlers();
  for (long long s = 0; s < steps && !interrupt_requested(); ++s) {
    sim.step();
    contact.update(sim);
    recorder.after_step(sim);
    if ((s & 63) == 0 || s + 1 == steps)
      meter(static_cast<int>(std::min<long long>(s + 1, 1 << 30)),
            static_cast<int>(std::min<long long>(steps, 1 << 30)));
  }
  const bool stopped = interrupt_requested();
  const viz::RunReport report = recorder.finish(sim, stopped);
  for (const fs::path& f : report.files) std::printf("wrote %s\n", f.c_str());
  if (!report.animation_note.empty()) std::fprintf(stderr, "%s\n", report.animation_note.c_str());
  if (stopped) {
    std::fprintf(stderr, "sixmat: interrupted after step %lld\n", static_cast<long long>(sim.step_count()));
    return kInterrupted;
  }
  if (!is_animation(out)) {
    // Pictures of the final state, one per view, with the tracks of the run.
    for (const std::string& v : views) {
      viz::PictureSpec ps = picture;
      ps.camera.view = v;
      fs::path f = out;
      if (views.size() > 1)
        f = out.parent_path() / (out.stem().string() + "_" + v + out.extension().string());
      viz::write_world_picture(sim, recorder.tracks(sim), f, ps);
      std::printf("wrote %s\n", f.c_str());
    }
  }
  return kOk;
}

}  // namespace

int render_command(const std::vector<std::string>& argv) {
  Args args(
      argv,
      {"out", "view", "frame", "frames", "size", "centre", "center", "scale", "zoom", "yaw",
       "pitch", "fit", "title", "fps", "max-frames", "world", "steps", "every", "metrics", "plugin-path", "set"},
      {"help", "quiet", "keep-frames", "no-terrain", "no-track", "no-legend", "no-annotations"});
  if (args.flag("help")) {
    std::fputs(kRenderHelp, stdout);
    std::fputs(kSetHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1)
    throw UsageError{"expected one input file (.xyz, .toml or .csv)"};
  const fs::path input = args.positionals()[0];
  const std::string ext = input.extension().string();
  const bool quiet = args.flag("quiet");

  viz::PictureSpec picture;
  if (auto s = args.value("size")) {
    const auto wh = split_fields(*s, 'x');
    if (wh.size() != 2) throw UsageError{"--size expects WxH, e.g. 1200x800, not '" + *s + "'"};
    const long long w = parse_whole("size", wh[0]), h = parse_whole("size", wh[1]);
    if (w < 16 || h < 16 || w > 16384 || h > 16384)
      throw UsageError{"--size must lie within 16x16 .. 16384x16384"};
    picture.width = static_cast<int>(w), picture.height = static_cast<int>(h);
  }
  std::string view = args.value("view").value_or("three_quarter");
  std::vector<std::string> views = {view};
  if (view == "all") {
    views = viz::view_names();
    view = "three_quarter";
  } else {
    try {
      viz::view_angles(view);
    } catch (const std::invalid_argument& e) {
      throw UsageError{std::string("--view: ") + e.what()};
    }
  }
  picture.camera.view = view;
  if (auto c = args.value("centre") ? args.value("centre") : args.value("center")) {
    const auto xyz = split_fields(*c, ',');
    if (xyz.size() != 3) throw UsageError{"--centre expects X,Y,Z, not '" + *c + "'"};
    picture.camera.centre = Eigen::Vector3d(number_in("centre", xyz[0], -kMaxCoordinate, kMaxCoordinate),
                                            number_in("centre", xyz[1], -kMaxCoordinate, kMaxCoordinate),
                                            number_in("centre", xyz[2], -kMaxCoordinate, kMaxCoordinate));
  }
  if (auto v = args.value("scale")) picture.camera.scale = number_in("scale", *v, kMinScale, kMaxScale);
  if (auto v = args.value("zoom")) picture.camera.zoom = number_in("zoom", *v, kMinZoom, kMaxZoom);
  if (picture.camera.scale && *picture.camera.scale * picture.camera.zoom > kMaxPixelsPerUnit) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--scale x --zoom must be at most %g pixels per unit, not %g", kMaxPixelsPerUnit,
                  *picture.camera.scale * picture.camera.zoom);
    throw UsageError{buf};
  }
  if (auto v = args.value("yaw")) picture.camera.yaw = number_in("yaw", *v, -kMaxAngle, kMaxAngle);
  if (auto v = args.value("pitch")) {
    picture.camera.pitch = number_in("pitch", *v, -90, 90);
  }
  const std::string fit = args.value("fit").value_or("auto");
  try {
    picture.fit = viz::parse_fit(fit);
  } catch (const std::invalid_argument&) {
    throw UsageError{"--fit expects auto, entities or all, not '" + fit + "'"};
  }
  picture.title = args.value("title").value_or("");
  picture.render.terrain = !args.flag("no-terrain");
  picture.render.tracks = !args.flag("no-track");
  picture.render.legend = !args.flag("no-legend");
  picture.render.annotations = !args.flag("no-annotations");
  viz::AnimationOptions anim;
  anim.fps = static_cast<int>(args.integer("fps", 1, 240).value_or(20));
  anim.keep_frames = args.flag("keep-frames");
  anim.stop_requested = [] { return interrupt_requested(); };
  anim.on_encoder = [](int pid) { set_encoder_pid(pid); };
  const long long max_frames = args.integer("max-frames", 2, viz::kMaxAnimationFrames).value_or(600);

  fs::path out = args.value("out").value_or("");
  if (out.empty())
    out = ext == ".csv" ? input.parent_path() / input.stem()
                        : fs::path(input).replace_extension(".png");
  if (ext != ".csv" && out.extension() != ".png" && !is_animation(out)) {
    throw UsageError{"--out must end in .png, .mp4 or .gif, not '" + out.string() + "'"};
  }
  if (is_animation(out) && views.size() > 1)
    throw UsageError{"--view all makes pictures, not an animation"};

  try {
    if (ext == ".csv") {
      for (const fs::path& f :
           viz::write_metrics_plots(input, out, picture.width, picture.height)) {
        std::printf("wrote %s\n", f.c_str());
      }
      return kOk;
    }
    if (ext == ".toml")
      return render_world(args, input.string(), picture, views, out, anim, max_frames, quiet);
    if (ext != ".xyz" && ext != ".extxyz") {
      throw UsageError{"cannot tell what '" + input.string() +
                       "' is: expected .xyz, .toml or .csv"};
    }
    viz::TrajectoryRenderSpec spec;
    spec.trajectory = input;
    spec.camera = picture.camera;
    spec.width = picture.width, spec.height = picture.height;
    spec.render = picture.render;
    spec.fit = picture.fit;
    spec.max_frames = static_cast<int>(max_frames);
    spec.title = picture.title;
    std::shared_ptr<OverlayFromWorld> overlays;
    if (auto w = args.value("world")) {
      overlays = std::make_shared<OverlayFromWorld>(args, *w);
      spec.overlays = [overlays](const viz::XyzReader& r, const viz::XyzFrame& f) {
        return (*overlays)(r, f);
      };
    }
    if (is_animation(out)) {
      viz::FrameRange range;
      if (auto fr = args.value("frames")) {
        const auto parts = split_fields(*fr, ':');
        if (parts.size() < 2 || parts.size() > 3)
          throw UsageError{"--frames expects A:B or A:B:S, not '" + *fr + "'"};
        range.first = static_cast<int>(parse_whole("frames", parts[0]));
        range.last = static_cast<int>(parse_whole("frames", parts[1]));
        if (parts.size() == 3) range.stride = static_cast<int>(parse_whole("frames", parts[2]));
      }
      auto meter = std::make_shared<Meter>(!quiet, "frame");
      spec.progress = [meter](int done, int total) { (*meter)(done, total); };
      install_interrupt_handlers();
      std::string cap_note;
      const viz::AnimationResult r = viz::render_trajectory_animation(spec, range, out, anim, &cap_note);
      if (!cap_note.empty() && !quiet) std::fprintf(stderr, "%s\n", cap_note.c_str());
      if (r.encoded) std::printf("wrote %s (%d frames)\n", r.output.c_str(), r.frames);
      if (!r.note.empty()) std::fprintf(stderr, "%s\n", r.note.c_str());
      if (interrupt_requested()) {
        std::fprintf(stderr, "sixmat: interrupted: %d frames drawn%s\n", r.frames,
                     r.encoded ? (", in " + r.output.string()).c_str() : "");
        return kInterrupted;
      }
      return kOk;
    }
    const int frame = static_cast<int>(args.integer("frame", -(1LL << 30), 1LL << 30).value_or(-1));
    for (const fs::path& f : viz::render_trajectory_views(spec, frame, views, out)) {
      std::printf("wrote %s\n", f.c_str());
    }
    {
      viz::XyzReader probe(input);
      viz::XyzFrame first;
      probe.next(first);
      if (!probe.terrain_warning().empty()) std::fprintf(stderr, "sixmat: warning: %s\n", probe.terrain_warning().c_str());
    }
    return kOk;
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const viz::NothingToDraw& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const viz::XyzError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {  // OutputPathError (a link or FIFO where a picture goes): 2
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return exit_code_of(e);
  }
}

}  // namespace sixmat::cli

#endif  // __has_include("trajectory_render.h")
