// `sixmat bench accuracy WORLD`: every method over a range of steps against a
// converged reference (docs/methods.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sixmat/accuracy.h"
#include "bench.h"
#include "bounded_read.h"
#include "bench_charts.h"
#include "text_fields.h"
#include "plot.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

const char* kAccuracyHelp =
    "usage: sixmat bench accuracy WORLD.toml [options]\n"
    "\n"
    "Runs the world with each method (paper and substep k, verlet, rk4,\n"
    "implicit) at h = T, T/2, T/4, ... and measures, against a reference\n"
    "(rk4, h = T/64, checked against h = T/32):\n"
    "  max deviation  max over particles and sampled steps of |p - p_ref|\n"
    "  behaviour      max over entities of the relative error of the\n"
    "                 centroid's displacement over the horizon\n"
    "and the cost: CPU time per T-step (one thread; fastest of up to 3 runs)\n"
    "and counted operations per T-step. The horizon is cut to half the\n"
    "scene's chaos horizon when that is shorter (docs/model.md section 7).\n"
    "Writes NAME.csv, NAME.png (cost against max deviation, log-log, Pareto\n"
    "front ringed) and NAME_behaviour.png.\n"
    "\n"
    "  --steps N           horizon in T-steps (default: the world's steps, at most 2000)\n"
    "  --max-substeps K    largest k of h = T/k (default 16; rk4 stops at K/2)\n"
    "  --out DIR           folder for the files (default: .)\n"
    "  --name NAME         file prefix (default: accuracy_<world file stem>)\n"
    "  --replot CSV        draw the charts again from a CSV this bench wrote (its\n"
    "                      times kept); only the reference is run, for its uncertainty\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n";

struct Row {
  MethodRun run;
  double error = 0.0, behaviour = 0.0, us_per_T = 0.0;
  bool pareto = false;
};

std::string fmt(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

// One series per method family; the paper step is substep k = 1.
int family(Method m) { return m == Method::Paper ? 0 : static_cast<int>(m) - 1; }
const char* kFamilyName[] = {"paper = substep k=1, substep k", "verlet", "rk4", "implicit Euler"};

void write_chart(const std::vector<Row>& rows, double uncertainty, bool behaviour, const std::string& title,
                 const std::filesystem::path& file) {
  viz::LinePlot plot;
  plot.title = title;
  plot.x_label = "cost: CPU time per T-step (microseconds, one thread); each point labelled by its step h";
  plot.y_label = accuracy_y_label(behaviour);
  plot.log_x = plot.log_y = true;
  plot.highlight_name = "Pareto front";
  for (int f = 0; f < 4; ++f) {
    viz::Series s;
    s.name = kFamilyName[f];
    s.mark = viz::Mark::LineAndPoints;
    for (const Row& r : rows) {
      if (family(r.run.method) != f) continue;
      if (r.pareto) s.highlighted.push_back(s.x.size());
      s.x.push_back(r.us_per_T);
      s.y.push_back(behaviour ? r.behaviour : r.error);
      // Each point says its step: h = T / k.
      s.labels.push_back(r.run.substeps == 1 ? std::string("T") : fmt("T/%d", r.run.substeps));
    }
    if (!s.x.empty()) plot.series.push_back(std::move(s));
  }
  if (!behaviour && uncertainty > 0) {
    double lo = INFINITY, hi = 0;
    for (const Row& r : rows) lo = std::min(lo, r.us_per_T), hi = std::max(hi, r.us_per_T);
    viz::Series s;
    s.name = "reference's own uncertainty";
    s.x = {lo, hi};
    s.y = {uncertainty, uncertainty};
    plot.series.push_back(std::move(s));
  }
  viz::write_line_plot(plot, file);
  std::fprintf(stderr, "wrote %s\n", file.string().c_str());
}

/// The rows of a CSV this bench wrote (its header as below), for --replot.
std::vector<Row> read_rows(const std::filesystem::path& csv) {
  // Bounded and regular files only (support/bounded_read.h), as every read.
  std::istringstream in(read_bounded_file(csv, kMaxChartCsvBytes, "the bench's CSV"));
  std::string line;
  std::getline(in, line);
  if (line.rfind("method,substeps,h_over_T,", 0) != 0)
    throw std::runtime_error(csv.string() + ":1: not a CSV of sixmat bench accuracy");
  std::vector<Row> rows;
  long long n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_fields(line, ',');
    const auto m = f.size() == 10 ? parse_method(f[0]) : std::nullopt;
    if (!m) throw std::runtime_error(csv.string() + ":" + std::to_string(n) + ": not a row of this bench");
    Row r;
    r.run.method = *m;
    r.run.substeps = std::stoi(f[1]);
    r.us_per_T = std::strtod(f[5].c_str(), nullptr);
    r.error = std::strtod(f[6].c_str(), nullptr);
    r.behaviour = std::strtod(f[7].c_str(), nullptr);
    r.pareto = f[8] == "1";
    r.run.stable = f[9] == "1";
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

int bench_accuracy(const std::vector<std::string>& argv) {
  Args args(argv, {"steps", "max-substeps", "out", "name", "plugin-path", "replot"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kAccuracyHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  const std::string file = args.positionals()[0];
  const int max_k = static_cast<int>(args.integer("max-substeps", 1, 1024).value_or(16));
  const std::filesystem::path out = args.value("out").value_or(".");
  const std::string name =
      args.value("name").value_or("accuracy_" + std::filesystem::path(file).stem().string());
  std::optional<Simulation> sim;
  try {
    sim.emplace(load_world(args, file, false));
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  }
  std::int64_t horizon = args.integer("steps", 1, 1'000'000).value_or(std::min<long long>(sim->planned_steps(), 2000));
  horizon = std::max<std::int64_t>(horizon, 1);
  try {
    const std::int64_t chaos = chaos_horizon(*sim, horizon);
    if (chaos > 0) {
      std::fprintf(stderr, "chaos horizon: runs 1e-12 apart differ by 1e-6 after %lld steps; measuring over %lld\n",
                   static_cast<long long>(chaos), static_cast<long long>(std::max<std::int64_t>(1, chaos / 2)));
      horizon = std::max<std::int64_t>(1, chaos / 2);
    }
    const std::int64_t every = sample_interval(*sim, horizon);
    const MethodRun ref = run_method(*sim, Method::RK4, 64, horizon, every);
    const MethodRun ref_half = run_method(*sim, Method::RK4, 32, horizon, every);
    if (!ref.stable) {
      std::fprintf(stderr, "sixmat: runtime failure: the reference diverged: %s\n", ref.failure.c_str());
      return kRuntimeFailure;
    }
    const double uncertainty = max_deviation(ref_half, ref);
    std::fprintf(stderr, "reference: rk4 h=T/64 over %lld steps; against h=T/32 it differs by %.3g\n",
                 static_cast<long long>(horizon), uncertainty);
    if (auto replot = args.value("replot")) {
      std::vector<Row> rows = read_rows(*replot);
      const std::string title = fmt("Speed against accuracy: %s, %lld T-steps (T = %g)",
                                    std::filesystem::path(file).filename().string().c_str(),
                                    static_cast<long long>(horizon), sim->time_step());
      std::error_code ec;
      std::filesystem::create_directories(out, ec);
      write_chart(rows, uncertainty, false, title, out / (name + ".png"));
      write_chart(rows, uncertainty, true, title, out / (name + "_behaviour.png"));
      return kOk;
    }
    std::vector<Row> rows;
    auto add = [&](Method m, int k) {
      Row r;
      r.run = run_method(*sim, m, k, horizon, every, 0.3);
      r.error = max_deviation(r.run, ref);
      r.behaviour = behaviour_error(r.run, ref);
      r.us_per_T = r.run.stable ? 1e6 * r.run.seconds / static_cast<double>(horizon) : NAN;
      std::fprintf(stderr, "  %-18s max deviation %-10.3g behaviour %-10.3g %9.2f us per T %s\n",
                   describe_method(m, k).c_str(), r.error, r.behaviour, r.us_per_T,
                   r.run.stable ? "" : ("diverged: " + r.run.failure).c_str());
      rows.push_back(std::move(r));
    };
    add(Method::Paper, 1);
    for (int k = 2; k <= max_k; k *= 2) add(Method::Substep, k);
    for (int k = 1; k <= max_k; k *= 2) add(Method::Verlet, k);
    for (int k = 1; k <= std::max(1, max_k / 2); k *= 2) add(Method::RK4, k);
    for (int k = 1; k <= max_k; k *= 2) add(Method::Implicit, k);
    std::vector<double> cost, err;
    for (const Row& r : rows) cost.push_back(r.us_per_T), err.push_back(r.error);
    const std::vector<bool> front = pareto_front(cost, err);
    std::string csv =
        "method,substeps,h_over_T,evaluations_per_T,operations_per_T,us_per_T,max_deviation,behaviour_error,"
        "pareto,stable\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      Row& r = rows[i];
      r.pareto = front[i];
      csv += fmt("%s,%d,%.17g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d\n", method_name(r.run.method), r.run.substeps,
                 1.0 / r.run.substeps, r.run.evaluations_per_T, r.run.work_per_T, r.us_per_T, r.error,
                 r.behaviour, r.pareto ? 1 : 0, r.run.stable ? 1 : 0);
    }
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    write_bench_csv(out / (name + ".csv"), csv);
    const std::string title = fmt("Speed against accuracy: %s, %lld T-steps (T = %g)",
                                  std::filesystem::path(file).filename().string().c_str(),
                                  static_cast<long long>(horizon), sim->time_step());
    write_chart(rows, uncertainty, false, title, out / (name + ".png"));
    write_chart(rows, uncertainty, true, title, out / (name + "_behaviour.png"));
    std::printf("Pareto front (cheapest first):\n");
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].pareto) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
    for (std::size_t i : order) {
      std::printf("  %-18s %9.2f us per T   max deviation %.3g\n",
                  describe_method(rows[i].run.method, rows[i].run.substeps).c_str(), rows[i].us_per_T,
                  rows[i].error);
    }
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  return kOk;
}

}  // namespace sixmat::cli
