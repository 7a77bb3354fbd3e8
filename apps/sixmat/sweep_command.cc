// `sixmat sweep SWEEP.toml`: many runs of one world with keys varied
// (docs/sweeps.md), on every core of this process and, under mpirun, across
// the ranks of the job; one table row per run, plots, shares, final states.
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "cli.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "output_folder.h"
#include "plural.h"
#include "run_lock.h"
#include "sweep_mpi.h"
#include "sweep_outputs.h"
#include "sweep_plot.h"
#include "sweep_runner.h"
#include "sixmat/table_sidecar.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

namespace {

const char* kSweepHelp =
    "usage: sixmat sweep SWEEP.toml [options]\n"
    "       mpirun -n K sixmat sweep SWEEP.toml [options]\n"
    "\n"
    "Runs the sweep file's base world once per combination of its [[vary]] keys,\n"
    "each run as `sixmat run` would run it (bit for bit), and writes one CSV row\n"
    "per run: the varied values, how the run ended (finished, left_terrain or\n"
    "diverged at end_step, naming entity and particle, or failed with its\n"
    "message), displacement, progress along the terrain, the metrics' final\n"
    "values and the wall time; then the file's plots and shares (docs/sweeps.md).\n"
    "Runs go on every core, one thread each; under mpirun rank 0 hands runs to\n"
    "the ranks as they finish and alone writes the outputs. Ctrl-C stops after\n"
    "the running runs; the table keeps every finished run, whole.\n"
    "Exit 0 when the runs were made (failing runs are rows), 2 on a bad sweep\n"
    "file, 130 when interrupted.\n"
    "\n"
    "  --out DIR           folder for the table and the plots (default: .)\n"
    "  --dump-dir DIR      also write each run's final state as DIR/run_<k>.csv, the file\n"
    "                      `sixmat run --dump-state` writes (none for a diverged run)\n"
    "  --jobs N            runs at once in this process (default: every core, shared\n"
    "                      among the ranks of one machine)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --list              print each run as the `sixmat run` command it equals, and exit\n"
    "  --allow-any-path    let output paths be absolute or contain '..'\n"
    "  --quiet             no progress and no summary\n";

// Shell words: plain, or in single quotes.
std::string shell_word(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+") ==
                        std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void list_runs(const sweep::SweepSpec& spec, const sweep::Overrides& extra, long long total) {
  for (long long r = 0; r < total; ++r) {
    std::string line = "sixmat run " + shell_word(spec.world.string());
    for (const auto& [k, v] : sweep::run_overrides(spec, extra, sweep::run_values(spec, r))) {
      line += " --set " + shell_word(k + "=" + v);
    }
    if (spec.duration) line += "  # and --set simulation.steps=round(duration / time_step)";
    std::printf("%s\n", line.c_str());
  }
}

// The plots' and shares' columns exist: checked before any run.
void check_columns(const sweep::SweepSpec& spec, const sweep::Table& table) {
  std::vector<std::string> errors;
  std::string known;
  for (const std::string& c : table.columns()) known += (known.empty() ? "" : ", ") + c;
  auto need = [&](const std::string& column, const std::string& at, const char* what) {
    if (!column.empty() && !table.has(column)) {
      errors.push_back(at + ": " + what + " '" + column + "' is no column of the table (columns: " + known + ")");
    }
  };
  for (const sweep::PlotSpec& p : spec.plots) {
    need(p.x, p.place, "x");
    need(p.y, p.place, "y");
    need(p.series, p.place, "series");
  }
  for (const sweep::ShareSpec& s : spec.shares) need(s.column, s.place, "column");
  if (!errors.empty()) throw InputError(errors);
}

// The table's and the plots' names, before any run: each under --out
// (unless --allow-any-path) and writable there, or an error at its
// file:line:col.
void check_output_names(const sweep::SweepSpec& spec, const OutputFolder& folder, bool allow_any) {
  std::vector<std::string> errors;
  auto check = [&](const std::string& name, const std::string& at) {
    try {
      (void)output_path(folder.path(), name, allow_any);
      folder.check_writable(name);
    } catch (const std::exception& e) {  // std::invalid_argument, OutputPathError
      errors.push_back(at + ": " + e.what());
    }
  };
  check(spec.table, spec.table_place);
  for (const sweep::PlotSpec& p : spec.plots) check(p.file, p.file_place);
  if (!errors.empty()) throw InputError(errors);
}

// The world of run 0 gives the columns; when it does not load, the base world.
// `world_text` and `time_step` are that world's, for the table's sidecar.
std::vector<std::string> probe_columns(const sweep::RunSetup& setup, int& threads, std::string& world_text,
                                       double& time_step) {
  auto columns = [&](const Simulation& sim) {
    if (threads == 0) threads = sim.threads();  // the world's own choice
    world_text = sim.text();
    time_step = sim.time_step();
    return sweep::record_columns(*setup.spec, sim);
  };
  try {
    return columns(sweep::load_run(setup, 0));
  } catch (const InputError&) {
    LoadOptions o;
    o.plugin_path = setup.plugin_path;
    o.set = setup.spec->set;
    o.set.insert(o.set.end(), setup.extra.begin(), setup.extra.end());
    return columns(Simulation::load(setup.spec->world, o));
  }
}

struct Plan {
  sweep::SweepSpec spec;
  sweep::RunSetup setup;
  long long total = 0;
  int jobs = 1, workers = 1;
};

// Rank 0 (or the only process): the outputs around the runs.
int sweep_root(Plan& plan, const Args& args, const std::function<long long(const sweep::Hooks&)>& run) {
  const sweep::SweepSpec& spec = plan.spec;
  const bool quiet = args.flag("quiet"), allow_any = args.flag("allow-any-path");
  // The sweep's folder is a run's: one sweep or run at a time writes in it.
  const OutputFolder folder(args.value("out").value_or("."), allow_any);
  const RunLock lock(folder.fd(), ".sixmat.lock", "the output folder " + folder.path().string(),
                     lock_holder("sixmat sweep", spec.file));
  check_output_names(spec, folder, allow_any);
  std::unique_ptr<OutputFolder> dumps;
  if (args.value("dump-dir")) dumps = std::make_unique<OutputFolder>(*args.value("dump-dir"), allow_any);
  int threads = spec.threads;
  std::string world_text;
  double time_step = 0.0;
  std::vector<std::string> recorded = probe_columns(plan.setup, threads, world_text, time_step);
  const sweep::Table table(spec, recorded);
  check_columns(spec, table);
  plan.setup.threads = std::max(1, threads);
  plan.workers = std::max(1, plan.jobs / plan.setup.threads);
  SweepOutputs outputs(table, folder, spec.table, dumps.get(), plan.total, !quiet);
  // The sidecar beside the table, under --out as the table is (OutputFolder: no link followed).
  folder.write_file(spec.table + ".json",
                    table.sidecar(outputs.table_file().filename().string(), world_text, time_step));
  install_interrupt_handlers();
  sweep::Hooks hooks;
  hooks.stop = [] { return interrupt_requested(); };
  hooks.result = [&](sweep::RunResult&& r) { outputs.put(std::move(r)); };
  hooks.tick = [&] { outputs.tick(); };
  const long long handed = run(hooks);
  const std::vector<sweep::RunResult>& rows = outputs.finish();
  const bool interrupted = handed < plan.total || static_cast<long long>(rows.size()) < plan.total;
  std::vector<std::string> wrote = {outputs.table_file().string(), sidecar_file(outputs.table_file()).string()};
  int status = interrupted ? kInterrupted : kOk;
  for (const sweep::PlotSpec& p : spec.plots) {
    try {
      write_sweep_plot(p, table, rows, folder);
      wrote.push_back(folder.join(p.file).string());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
      if (status == kOk) status = kRuntimeFailure;
    }
  }
  if (!quiet) {
    const double s = outputs.seconds();
    std::printf("%s: %s in %.3f s (%.3g runs/s, %d at a time, %s each): %lld finished, %lld left the "
                "terrain, %lld diverged, %lld failed\n",
                spec.file.c_str(), plural(static_cast<long long>(rows.size()), "run").c_str(), s,
                s > 0 ? rows.size() / s : 0.0, plan.workers, plural(plan.setup.threads, "thread").c_str(),
                outputs.count(sweep::End::Finished),
                outputs.count(sweep::End::LeftTerrain), outputs.count(sweep::End::Diverged),
                outputs.count(sweep::End::Failed));
    for (const sweep::ShareSpec& sh : spec.shares) std::printf("%s\n", share_line(sh, table, rows).c_str());
    for (const std::string& f : wrote) std::printf("wrote %s\n", f.c_str());
  }
  if (interrupted) {
    std::fprintf(stderr, "sixmat: interrupted: %zu of %lld runs done; the table holds them\n", rows.size(),
                 plan.total);
  }
  return status;
}

}  // namespace

int sweep_command(const std::vector<std::string>& argv) {
  Args args(argv, {"out", "dump-dir", "jobs", "set", "plugin-path"}, {"help", "quiet", "list", "allow-any-path"});
  if (args.flag("help")) {
    std::fputs(kSweepHelp, stdout);
    std::fputs(kSetHelp, stdout);
    std::fputs("                      (for every run, before the varied keys)\n", stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one sweep file"};
  const sweep::Overrides extra = args.overrides();
  const auto jobs_opt = args.integer("jobs", 1, 4096);
  Plan plan;
  try {
    plan.spec = sweep::read_sweep_file(args.positionals()[0]);
  } catch (const InputError& e) {
    for (const std::string& line : e.messages()) std::fprintf(stderr, "sixmat: error: %s\n", line.c_str());
    return kBadInput;
  }
  plan.total = sweep::run_count(plan.spec);
  if (args.flag("list")) {
    list_runs(plan.spec, extra, plan.total);
    return kOk;
  }
  plan.setup.spec = &plan.spec;
  plan.setup.extra = extra;
  for (const std::string& p : args.values("plugin-path")) plan.setup.plugin_path.emplace_back(p);
  plan.setup.terrains = std::make_shared<TerrainStore>();
  plan.setup.dump = args.value("dump-dir").has_value();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto fail = [](const std::exception& e) {
    if (auto* ie = dynamic_cast<const InputError*>(&e)) {
      for (const std::string& line : ie->messages()) std::fprintf(stderr, "sixmat: error: %s\n", line.c_str());
    } else {
      std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    }
    return exit_code_of(e);
  };
  const int ranks = sweep::launched_ranks();
#if SIXMAT_HAVE_MPI
  if (ranks > 0) {
    sweep::Mpi mpi;
    plan.jobs = static_cast<int>(jobs_opt.value_or(std::max(1, cores / mpi.local_size())));
    if (mpi.rank() != 0) {
      // Rank 0 probes the world; the others learn its threads per run from the same file.
      int threads = plan.spec.threads;
      if (threads == 0) {
        try {
          threads = sweep::load_run(plan.setup, 0).threads();
        } catch (const std::exception&) {
          threads = 1;
        }
      }
      plan.setup.threads = std::max(1, threads);
      install_interrupt_handlers();
      sweep::Hooks hooks;
      hooks.stop = [] { return interrupt_requested(); };
      sweep::run_rank(plan.setup, std::max(1, plan.jobs / plan.setup.threads), hooks, mpi);
      return kOk;
    }
    try {
      return sweep_root(plan, args, [&](const sweep::Hooks& hooks) {
        return sweep::run_root(plan.setup, plan.total, plan.workers, hooks, mpi);
      });
    } catch (const std::exception& e) {
      const int code = fail(e);
      if (mpi.size() > 1) mpi.abort(code);  // the other ranks wait for runs that will not come
      return code;
    }
  }
#else
  if (ranks > 1) {
    std::fprintf(stderr, "sixmat: error: started as one of %d MPI ranks, but this sixmat was built without MPI "
                         "(install libopenmpi-dev and rebuild)\n", ranks);
    return kBadInput;
  }
#endif
  plan.jobs = static_cast<int>(jobs_opt.value_or(cores));
  try {
    return sweep_root(plan, args, [&](const sweep::Hooks& hooks) {
      return sweep::run_local(plan.setup, plan.total, plan.workers, hooks);
    });
  } catch (const std::exception& e) {
    return fail(e);
  }
}

}  // namespace sixmat::cli
