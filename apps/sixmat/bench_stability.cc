// `sixmat bench stability WORLD`: the largest stable step by bisection, two
// sweeps kept apart (issue 7, point 4; model.md section 6):
//   (i)  the paper scheme over its model step t (changing t changes the model);
//   (ii) each method over its integration step h with T fixed at the world's t,
//        h = j T / 64, M applied once per elapsed T.
// Unstable: a divergence detected by the kernel (non-finite value or runaway bond).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "accuracy.h"
#include "bench.h"
#include "divergence.h"
#include "integrator.h"
#include "plot.h"
#include "stability.h"
#include "step.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

const char* kStabilityHelp =
    "usage: sixmat bench stability WORLD.toml [options]\n"
    "\n"
    "(i)  the paper scheme over its model step t: bisection between the\n"
    "     world's t and a diverging t, to 0.5%;\n"
    "(ii) substep, verlet, rk4 and implicit over their integration step h on\n"
    "     the ODE with T = the world's t (model.md section 6): h = j T/64,\n"
    "     doubled or halved from h = T to a bracket, then bisected over j;\n"
    "     implicit Euler is tried up to h = 16 T.\n"
    "A trial runs N T-steps; it is unstable when the run diverges (a\n"
    "non-finite value, or a bond longer than 10 (rest length + 1)).\n"
    "Prints measured and predicted limits; writes NAME.csv, NAME_t.png and NAME_h.png.\n"
    "\n"
    "  --steps N           T-steps per trial (default 400)\n"
    "  --out DIR           folder for the files (default: .)\n"
    "  --name NAME         file prefix (default: stability_<world file stem>)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n";

std::string fmt(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

struct Trial {
  std::string sweep;  // "t" or "h"
  Method method;
  double value;       // t, or h / T
  bool stable;
  double max_stretch;
  std::int64_t steps_done;
};

// Runs `steps` T-steps with `advance` (one call = `per_call` T-steps),
// tracking the largest bond stretch.
template <class F>
Trial run_trial(World& w, std::int64_t steps, int per_call, F&& advance) {
  Trial t{};
  t.stable = true;
  try {
    while (w.step_count < steps) {
      advance();
      t.max_stretch = std::max(t.max_stretch, largest_bond_stretch(w));
    }
  } catch (const SimulationError&) {
    t.stable = false;
    t.max_stretch = std::max(t.max_stretch, largest_bond_stretch(w));
    if (!std::isfinite(t.max_stretch)) t.max_stretch = 1e300;
  }
  (void)per_call;
  t.steps_done = w.step_count;
  return t;
}

Trial time_step_trial(const WorldDefinition& def, double t, std::int64_t steps) {
  auto w = world_with_method(def, Method::Paper, 1);
  w->settings.time_step = t;
  Trial r = run_trial(*w, steps, 1, [&] { step(*w); });
  r.sweep = "t";
  r.method = Method::Paper;
  r.value = t;
  return r;
}

// h = j T / 64 as span n T covered by k steps, n / k = j / 64 in lowest terms.
Trial step_trial(const WorldDefinition& def, Method m, int j, std::int64_t steps) {
  auto w = world_with_method(def, m, 1);
  const int g = std::gcd(j, 64), n = j / g, k = 64 / g;
  Trial r = run_trial(*w, steps, n, [&] { advance_span(*w, n, k); });
  r.sweep = "h";
  r.method = m;
  r.value = j / 64.0;
  return r;
}

}  // namespace

int bench_stability(const std::vector<std::string>& argv) {
  Args args(argv, {"steps", "out", "name", "plugin-path"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kStabilityHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  const std::string file = args.positionals()[0];
  const std::int64_t steps = args.integer("steps", 1, 1'000'000).value_or(400);
  const std::filesystem::path out = args.value("out").value_or(".");
  const std::string name =
      args.value("name").value_or("stability_" + std::filesystem::path(file).stem().string());
  LoadedWorld lw;
  try {
    lw = load_world(args, file, true);
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  }
  const WorldDefinition& def = lw.definition;
  const double T = def.simulation.time_step;
  const StabilityPrediction pred = predict_stability(*lw.world);
  std::vector<Trial> trials;
  std::string summary;
  try {
    // (i) the paper scheme over t.
    const double t_pred = paper_time_step_limit(pred);
    double lo = T, hi = std::isfinite(t_pred) ? std::max(1.25 * t_pred, 1.25 * T) : 2 * T;
    trials.push_back(time_step_trial(def, lo, steps));
    double measured_t = NAN;
    if (trials.back().stable) {
      for (int tries = 0; tries < 8; ++tries) {
        trials.push_back(time_step_trial(def, hi, steps));
        if (!trials.back().stable) break;
        lo = hi;
        hi *= 1.5;
      }
      if (!trials.back().stable) {
        while (hi - lo > 0.005 * lo) {
          const double mid = 0.5 * (lo + hi);
          trials.push_back(time_step_trial(def, mid, steps));
          (trials.back().stable ? lo : hi) = mid;
        }
        measured_t = lo;
      }
    }
    summary += fmt("(i)  paper scheme over t: largest stable t = %.4g (predicted %.4g, measured/predicted %.3f)\n",
                   measured_t, t_pred, measured_t / t_pred);
    // (ii) each method over h, T fixed.
    for (Method m : {Method::Substep, Method::Verlet, Method::RK4, Method::Implicit}) {
      const int max_j = 64 * 16;
      int good = 0, bad = 0;  // largest stable j, smallest unstable j seen
      int j = 64;
      while (true) {
        trials.push_back(step_trial(def, m, j, steps));
        if (trials.back().stable) {
          good = j;
          if (j >= max_j) break;
          j *= 2;
        } else {
          bad = j;
          if (good > 0 || j == 1) break;
          j /= 2;
        }
      }
      while (bad > 0 && good > 0 && bad - good > 1 && (bad - good) > good / 100) {
        const int mid = (good + bad) / 2;
        trials.push_back(step_trial(def, m, mid, steps));
        (trials.back().stable ? good : bad) = mid;
      }
      const double predicted = method_step_limit(pred, m, T) / T;
      if (bad == 0) {
        summary += fmt("(ii) %-8s over h: stable up to h = %g T, the largest tried (predicted limit %s)\n",
                       method_name(m), good / 64.0, std::isfinite(predicted) ? fmt("%.3g T", predicted).c_str() : "none");
      } else {
        summary += fmt("(ii) %-8s over h: largest stable h = %.4g T (predicted %.4g T, measured/predicted %.3f)\n",
                       method_name(m), good / 64.0, predicted, good / 64.0 / predicted);
      }
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  std::string csv = "sweep,method,value,stable,max_stretch,steps_done\n";
  for (const Trial& t : trials) {
    csv += fmt("%s,%s,%.17g,%d,%.6g,%lld\n", t.sweep.c_str(), method_name(t.method), t.value, t.stable ? 1 : 0,
               t.max_stretch, static_cast<long long>(t.steps_done));
  }
  try {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    write_bench_csv(out / (name + ".csv"), csv);
    const std::string world_name = std::filesystem::path(file).filename().string();
    for (const char* sweep : {"t", "h"}) {
      viz::LinePlot plot;
      const bool over_t = sweep[0] == 't';
      plot.title = over_t ? fmt("Stability of the paper scheme over its model step t: %s (predicted limit %.4g)",
                                world_name.c_str(), paper_time_step_limit(pred))
                          : fmt("Stability over the integration step h, T = %g fixed: %s", T, world_name.c_str());
      plot.x_label = over_t ? "model time step t" : "integration step h / T";
      plot.y_label = fmt("largest bond stretch in %lld T-steps (divergence: stopped)", static_cast<long long>(steps));
      plot.log_x = plot.log_y = true;
      plot.highlight_name = "largest stable step found";
      std::vector<Method> methods = over_t ? std::vector<Method>{Method::Paper}
                                           : std::vector<Method>{Method::Substep, Method::Verlet, Method::RK4,
                                                                 Method::Implicit};
      for (Method m : methods) {
        std::vector<const Trial*> ts;
        for (const Trial& t : trials) {
          if (t.sweep == sweep && t.method == m) ts.push_back(&t);
        }
        std::sort(ts.begin(), ts.end(), [](const Trial* a, const Trial* b) { return a->value < b->value; });
        viz::Series s;
        const double predicted = over_t ? paper_time_step_limit(pred) : method_step_limit(pred, m, T) / T;
        s.name = std::string(over_t ? "paper scheme" : method_name(m)) +
                 (std::isfinite(predicted) ? fmt(" (predicted limit %.3g%s)", predicted, over_t ? "" : " T") : "");
        s.mark = viz::Mark::LineAndPoints;
        double best = -1;
        std::size_t best_i = 0;
        for (const Trial* t : ts) {
          if (t->stable && t->value > best) best = t->value, best_i = s.x.size();
          s.x.push_back(t->value);
          s.y.push_back(std::min(t->max_stretch, 1e4));
        }
        if (best > 0) s.highlighted.push_back(best_i);
        plot.series.push_back(std::move(s));
      }
      const std::filesystem::path png = out / (name + "_" + sweep + ".png");
      viz::write_line_plot(plot, png);
      std::fprintf(stderr, "wrote %s\n", png.string().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  std::printf("%s: lambda_max(K) = %.4g (entity '%s', d = %g), %lld T-steps per trial\n%s", file.c_str(),
              pred.lambda_max, pred.entity >= 0 ? lw.world->layout.entities[pred.entity].name.c_str() : "-",
              pred.damping, static_cast<long long>(steps), summary.c_str());
  return kOk;
}

}  // namespace sixmat::cli
