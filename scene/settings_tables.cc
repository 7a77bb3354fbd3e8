#include "settings_tables.h"

#include "output_names.h"

#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace sixmat {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kMethods[] = {"paper", "substep", "verlet", "rk4", "implicit", "auto"};
const char* const kMethodList = "paper, substep, verlet, rk4, implicit, auto";

std::string num_text(double x) {
  std::ostringstream os;
  os.precision(15);
  os << x;
  return os.str();
}

// method, substeps, step and tolerance (docs/world_format.md [simulation];
// docs/methods.md). h = T / substeps; `step` is the same thing written as h.
void read_method(TomlReader& in, const toml::table& t, SimulationDef& sim, long long max_substeps) {
  const toml::node* method_node = t.get("method");
  std::string method = sim.auto_method ? "auto" : method_name(sim.method);
  if (method_node) {
    if (auto s = in.string(*method_node, "method")) {
      bool known = false;
      for (const char* m : kMethods) known = known || *s == m;
      if (!known) {
        in.errors().add(in.place(*method_node),
                        "unknown method \"" + shown(*s) + "\" (known: " + kMethodList + ")");
      }
      method = *s;
      sim.auto_method = method == "auto";
      sim.method = parse_method(method).value_or(Method::Paper);
    }
  }
  const bool substepping = method != "paper" && method != "auto";
  const toml::node* k_node = t.get("substeps");
  if (k_node) {
    if (auto x = in.integer(*k_node, "substeps", 1, max_substeps)) {
      sim.substeps = static_cast<int>(*x);
      if (!substepping && *x != 1) {
        in.errors().add(in.place(*k_node), "'substeps' = " + std::to_string(*x) +
                                               " needs method = \"substep\", "
                                               "\"verlet\", \"rk4\" or \"implicit\" (method \"" +
                                               method + "\" takes one step per time_step)");
      }
    }
  }
  if (auto n = t.get("step")) {
    if (auto h = in.positive(*n, "step", kInf)) {
      const double ratio = sim.time_step / *h, k = std::round(ratio);
      if (!substepping) {
        in.errors().add(in.place(*n),
                        "'step' needs method = \"substep\", \"verlet\", \"rk4\" or \"implicit\" "
                        "(method \"" +
                            method + "\" steps by time_step itself)");
      } else if (ratio < 1.0 - 1e-9) {
        in.errors().add(in.place(*n),
                        "'step' = " + num_text(*h) +
                            " is longer than time_step = " + num_text(sim.time_step) +
                            ": runs take steps h <= T (h > T: sixmat bench stability)");
      } else if (ratio > static_cast<double>(max_substeps) + 0.5) {
        in.errors().add(in.place(*n),
                        "'step' = " + num_text(*h) + " makes time_step / step = " + num_text(ratio) +
                            " substeps per time step; at most " + std::to_string(max_substeps) +
                            " (each costs a full evaluation of R, B and C)");
      } else if (std::abs(ratio - k) > 1e-9 * k) {
        in.errors().add(in.place(*n),
                        "'step' = " + num_text(*h) +
                            " does not divide time_step = " + num_text(sim.time_step) +
                            " into whole substeps (time_step / step = " + num_text(ratio) + ")");
      } else if (k_node && sim.substeps != static_cast<int>(k)) {
        in.errors().add(in.place(*n), "'step' = " + num_text(*h) + " means " +
                                          std::to_string(static_cast<long long>(k)) +
                                          " substeps but 'substeps' = " +
                                          std::to_string(sim.substeps) + ": give one of them");
      } else {
        sim.substeps = static_cast<int>(k);
      }
    }
  }
  const toml::node* tol_node = t.get("tolerance");
  if (tol_node) {
    if (auto x = in.positive(*tol_node, "tolerance", 1e6)) sim.tolerance = *x;
    if (method != "auto") {
      in.errors().add(
          in.place(*tol_node),
          "'tolerance' is read by method = \"auto\" only (method is \"" + method + "\")");
    }
  } else if (method == "auto" && method_node) {
    in.errors().add(in.place(*method_node),
                    "method = \"auto\" needs a 'tolerance' (the largest particle "
                    "deviation allowed against a converged reference, in length units)");
  }
}

}  // namespace

void read_simulation(TomlReader& in, const toml::table& t, SimulationDef& sim, long long max_substeps) {
  in.reject_unknown(t,
                    {"time_step", "steps", "method", "substeps", "step", "tolerance",
                     "runaway_stretch", "threads", "skin", "collide_entities"},
                    "[simulation]");
  if (auto n = t.get("time_step")) {
    if (auto x = in.positive(*n, "time_step", kInf)) sim.time_step = *x;
  }
  if (auto n = t.get("steps")) {
    if (auto x = in.integer(*n, "steps", 0, kMaxSteps)) sim.steps = *x;
  }
  read_method(in, t, sim, max_substeps);
  if (auto n = t.get("runaway_stretch")) {
    if (auto x = in.number(*n, "runaway_stretch", 1.0, 1e12)) sim.runaway_stretch = *x;
  }
  if (auto n = t.get("threads")) {
    if (auto x = in.integer(*n, "threads", 0, kMaxThreads)) sim.threads = static_cast<int>(*x);
  }
  if (auto n = t.get("skin")) {
    if (auto x = in.positive(*n, "skin", 100.0)) sim.skin = *x;
  }
  if (auto n = t.get("collide_entities")) {
    if (auto b = in.boolean(*n, "collide_entities")) sim.collide_entities = *b;
  }
}

void read_output(TomlReader& in, const toml::table& t, OutputDef& out) {
  in.reject_unknown(t,
                    {"trajectory", "every", "terrain_every_frame", "image", "view", "image_size",
                     "animation", "max_frames", "keep_frames", "metrics", "plots", "viewer",
                     "trajectory_precision", "metrics_layout"},
                    "[output]");
  for (auto [key, target] : {std::pair{"image", &out.image},
                             {"animation", &out.animation},
                             {"metrics", &out.metrics},
                             {"plots", &out.plots}}) {
    if (auto n = t.get(key)) {
      if (auto s = in.string(*n, key)) *target = *s;
    }
  }
  if (auto n = t.get("viewer")) {
    if (auto s = in.string(*n, "viewer")) {
      const bool html =
          (s->size() > 5 && s->ends_with(".html")) || (s->size() > 4 && s->ends_with(".htm"));
      if (!html)
        in.errors().add(in.place(*n), "'viewer' names an .html file (the browser viewer), not \"" +
                                          shown(*s) + "\"");
      out.viewer = *s;
    }
  }
  if (auto n = t.get("view")) {
    if (auto s = in.string(*n, "view")) {
      if (*s != "top" && *s != "side" && *s != "three_quarter") {
        in.errors().add(in.place(*n),
                        "unknown view \"" + shown(*s) + "\" (known: top, side, three_quarter)");
      }
      out.view = *s;
    }
  }
  if (auto n = t.get("image_size")) {
    if (auto xs = in.numbers(*n, "image_size", 2, 16, 8192)) out.image_size = *xs;
  }
  if (!out.plots.empty() && out.metrics.empty() && t.get("plots")) {
    in.errors().add(in.place(*t.get("plots")),
                    "'plots' are drawn from the metrics: set 'metrics' too");
  }
  if (auto n = t.get("trajectory")) {
    if (auto s = in.string(*n, "trajectory")) out.trajectory = *s;
  }
  if (auto n = t.get("every")) {
    if (auto x = in.integer(*n, "every", 1, kMaxSteps)) out.every = *x;
  }
  if (auto n = t.get("terrain_every_frame")) {
    if (auto b = in.boolean(*n, "terrain_every_frame")) out.terrain_every_frame = *b;
  }
  if (auto n = t.get("trajectory_precision")) {
    if (auto s = in.string(*n, "trajectory_precision")) {
      if (*s != "float64" && *s != "float32")
        in.errors().add(in.place(*n), "unknown trajectory_precision \"" + shown(*s) +
                                          "\" (known: float64, float32)");
      else if (!out.trajectory.ends_with(".nc"))
        in.errors().add(in.place(*n), "'trajectory_precision' is for a NetCDF trajectory (a .nc name)");
      out.trajectory_float32 = *s == "float32";
    }
  }
  if (auto n = t.get("metrics_layout")) {
    if (auto s = in.string(*n, "metrics_layout")) {
      if (*s != "wide" && *s != "long")
        in.errors().add(in.place(*n), "unknown metrics_layout \"" + shown(*s) + "\" (known: wide, long)");
      out.metrics_long = *s == "long";
    }
  }
  if (out.metrics_long && !out.plots.empty()) {
    in.errors().add(in.place(*t.get("metrics_layout")),
                    "'plots' are drawn from the wide metrics: metrics_layout = \"long\" has none");
  }
  if (auto n = t.get("max_frames")) {
    if (auto x = in.integer(*n, "max_frames", 2, 99999)) out.max_frames = *x;
  }
  if (auto n = t.get("keep_frames")) {
    if (auto b = in.boolean(*n, "keep_frames")) out.keep_frames = *b;
  }
  check_output_names(in, t, out);
}

}  // namespace sixmat
