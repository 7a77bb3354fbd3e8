// `sixmat bench stability WORLD`: the largest stable step by bisection, two
// sweeps kept apart (docs/model.md section 6):
//   (i)  the paper scheme over its model step t (changing t changes the model);
//   (ii) each method over its integration step h with T fixed at the world's t,
//        h = j T / 64, M applied once per elapsed T.
// Unstable: a divergence detected by the kernel (non-finite value or runaway bond).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "bench.h"
#include "bounded_read.h"
#include "bench_charts.h"
#include "text_fields.h"
#include "plot.h"
#include "sixmat/stability.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

const char* kStabilityHelp =
    "usage: sixmat bench stability WORLD.toml [options]\n"
    "\n"
    "(i)  the paper scheme over its model step t: bisection between the\n"
    "     world's t and a diverging t, to 0.5%;\n"
    "(ii) substep, verlet, rk4 and implicit over their integration step h on\n"
    "     the ODE with T = the world's t (docs/model.md section 6): h = j T/64,\n"
    "     doubled or halved from h = T to a bracket, then bisected over j;\n"
    "     implicit Euler is tried up to h = 16 T.\n"
    "A trial runs N T-steps; it is unstable when the run diverges (a\n"
    "non-finite value, a runaway bond) or a bond's stretch exceeds S: past\n"
    "the linear limit a mode can also saturate, large but bounded.\n"
    "Prints measured and predicted limits; writes NAME.csv, NAME_t.png and NAME_h.png.\n"
    "\n"
    "  --steps N           T-steps per trial (default 400)\n"
    "  --stretch S         stretch that counts as unstable (default 3; the model's\n"
    "                      scenes stay below 0.6, Roller on Rough Road about 1.6)\n"
    "  --out DIR           folder for the files (default: .)\n"
    "  --name NAME         file prefix (default: stability_<world file stem>)\n"
    "  --replot CSV        draw the charts again from a CSV this bench wrote\n"
    "                      (the prediction is computed again, nothing is run)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n";

std::string fmt(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

/// The trials of a CSV this bench wrote, for --replot.
void read_trials(const std::filesystem::path& csv, std::vector<StabilityTrial>& over_t,
                 std::vector<StabilityTrial>& over_h) {
  // Bounded and regular files only (support/bounded_read.h), as every read.
  std::istringstream in(read_bounded_file(csv, kMaxChartCsvBytes, "the bench's CSV"));
  std::string line;
  std::getline(in, line);
  if (line != "sweep,method,value,stable,max_stretch,steps_done")
    throw std::runtime_error(csv.string() + ":1: not a CSV of sixmat bench stability");
  long long n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_fields(line, ',');
    const auto m = f.size() == 6 ? parse_method(f[1]) : std::nullopt;
    if (!m || (f[0] != "t" && f[0] != "h_over_T"))
      throw std::runtime_error(csv.string() + ":" + std::to_string(n) + ": not a row of this bench");
    StabilityTrial t;
    t.method = *m;
    t.value = std::strtod(f[2].c_str(), nullptr);
    t.stable = f[3] == "1";
    t.max_stretch = std::strtod(f[4].c_str(), nullptr);
    t.steps_done = std::strtoll(f[5].c_str(), nullptr, 10);
    (f[0] == "t" ? over_t : over_h).push_back(t);
  }
}

}  // namespace

int bench_stability(const std::vector<std::string>& argv) {
  Args args(argv, {"steps", "stretch", "out", "name", "plugin-path", "replot"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kStabilityHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  const std::string file = args.positionals()[0];
  const std::int64_t steps = args.integer("steps", 1, 1'000'000).value_or(400);
  double stretch_limit = kUnstableStretch;
  if (auto v = args.value("stretch")) {
    char* end = nullptr;
    stretch_limit = std::strtod(v->c_str(), &end);
    if (end == v->c_str() || *end != '\0' || !(stretch_limit > 0) || !std::isfinite(stretch_limit)) {
      throw UsageError{"--stretch must be a positive number, not '" + *v + "'"};
    }
  }
  const std::filesystem::path out = args.value("out").value_or(".");
  const std::string name =
      args.value("name").value_or("stability_" + std::filesystem::path(file).stem().string());
  std::optional<Simulation> sim;
  try {
    sim.emplace(load_world(args, file, true));
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  }
  const double T = sim->time_step();
  const StabilityPrediction pred = predict_stability(*sim);
  std::vector<StabilityTrial> trials_t, trials_h;
  std::string summary;
  const std::optional<std::string> replot = args.value("replot");
  if (replot) {
    try {
      read_trials(*replot, trials_t, trials_h);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      return kRuntimeFailure;
    }
  }
  try {
    if (!replot) {  // with --replot the trials come from the CSV
    const double t_pred = paper_time_step_limit(pred);
    const double measured_t = measure_time_step_limit(*sim, std::isfinite(t_pred) ? 0.9 * t_pred : 2 * T, steps,
                                                      stretch_limit, trials_t);
    summary += fmt("(i)  paper scheme over t: largest stable t = %.4g (predicted %.4g, measured/predicted %.3f)\n",
                   measured_t, t_pred, measured_t / t_pred);
    for (Method m : {Method::Substep, Method::Verlet, Method::RK4, Method::Implicit}) {
      bool bracketed = false;
      const double good = measure_method_step_limit(*sim, m, steps, stretch_limit, trials_h, bracketed);
      const double predicted = method_step_limit(pred, m, T) / T;
      const std::string pred_text = std::isfinite(predicted) ? fmt("%.4g T", predicted) : std::string("none");
      if (!bracketed) {
        summary += fmt("(ii) %-8s over h: stable up to h = %g T, the largest tried (predicted limit %s)\n",
                       method_name(m), good, pred_text.c_str());
      } else if (std::isfinite(predicted)) {
        summary += fmt("(ii) %-8s over h: largest stable h = %.4g T (predicted %s, measured/predicted %.3f)\n",
                       method_name(m), good, pred_text.c_str(), good / predicted);
      } else {
        summary += fmt("(ii) %-8s over h: largest stable h = %.4g T (no limit predicted from the bonds: "
                       "C and R are explicit)\n", method_name(m), good);
      }
    }
    }
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  std::string csv = "sweep,method,value,stable,max_stretch,steps_done\n";
  for (const auto* list : {&trials_t, &trials_h}) {
    for (const StabilityTrial& t : *list) {
      csv += fmt("%s,%s,%.17g,%d,%.6g,%lld\n", list == &trials_t ? "t" : "h_over_T", method_name(t.method),
                 t.value, t.stable ? 1 : 0, t.max_stretch, static_cast<long long>(t.steps_done));
    }
  }
  try {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (!replot) write_bench_csv(out / (name + ".csv"), csv);
    const std::string world_name = std::filesystem::path(file).filename().string();
    for (const char* sweep : {"t", "h"}) {
      viz::LinePlot plot;
      const bool over_t = sweep[0] == 't';
      plot.title = over_t ? fmt("Stability of the paper scheme over its model step t: %s", world_name.c_str())
                          : fmt("Stability over the integration step h, T = %g fixed: %s", T, world_name.c_str());
      plot.x_label = over_t ? "model time step t (time units)" : "integration step h / T (a ratio)";
      plot.y_label = stability_y_label(steps, stretch_limit);
      plot.log_x = plot.log_y = true;
      plot.highlight_name = "largest stable step found";
      std::vector<Method> methods = over_t ? std::vector<Method>{Method::Paper}
                                           : std::vector<Method>{Method::Substep, Method::Verlet, Method::RK4,
                                                                 Method::Implicit};
      for (Method m : methods) {
        std::vector<const StabilityTrial*> ts;
        for (const StabilityTrial& t : over_t ? trials_t : trials_h) {
          if (t.method == m) ts.push_back(&t);
        }
        std::sort(ts.begin(), ts.end(),
                  [](const StabilityTrial* a, const StabilityTrial* b) { return a->value < b->value; });
        viz::Series s;
        const double predicted = over_t ? paper_time_step_limit(pred) : method_step_limit(pred, m, T) / T;
        s.name = std::string(over_t ? "paper scheme" : method_name(m)) +
                 (std::isfinite(predicted) ? fmt(" (predicted limit %.3g%s)", predicted, over_t ? "" : " T") : "");
        s.mark = viz::Mark::LineAndPoints;
        double best = -1;
        std::size_t best_i = 0;
        for (const StabilityTrial* t : ts) {
          if (t->stable && t->value > best) best = t->value, best_i = s.x.size();
          s.x.push_back(t->value);
          s.y.push_back(plotted_stretch(t->max_stretch, stretch_limit));
        }
        if (best > 0) s.highlighted.push_back(best_i);
        // The prediction as a line, in the series' colour.
        if (std::isfinite(predicted)) {
          plot.vertical_lines.push_back(
              {predicted,
               fmt("predicted %s %.3g%s", over_t ? "limit" : method_name(m), predicted, over_t ? "" : " T"),
               static_cast<int>(plot.series.size())});
        }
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
              pred.lambda_max, pred.entity >= 0 ? sim->entities()[pred.entity].name.c_str() : "-",
              pred.damping, static_cast<long long>(steps), summary.c_str());
  return kOk;
}

}  // namespace sixmat::cli
