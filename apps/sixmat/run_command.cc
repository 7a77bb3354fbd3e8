// `sixmat run WORLD.toml`: its options; the run itself is run_world.cc,
// which `sixmat resume` (resume_command.cc) shares.
#include <cstdio>
#include <optional>

#include "cli.h"
#include "output_checks.h"
#include "run_world.h"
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
    "  --steps N           the step count to end at: N steps from the initial state\n"
    "                      (default: [simulation] steps)\n"
    "  --threads K         threads (0 = automatic: every core, at most one per 384\n"
    "                      moving particles; default: [simulation] threads)\n"
    "  --out DIR           folder for the world's outputs (default: .); one run at a\n"
    "                      time (a second is refused, naming the first)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --dump-state FILE   write the final state of every moving particle as CSV\n"
    "                      (index,entity,local,x,y,z,vx,vy,vz,mx,my,mz; %.17g)\n"
    "  --checkpoint FILE   write a checkpoint to FILE (atomically) when the run stops,\n"
    "                      is interrupted or ends; `sixmat resume FILE` goes on from it\n"
    "  --checkpoint-every K  also every K steps\n"
    "  --allow-any-path    let output paths be absolute or contain '..', and follow\n"
    "                      symbolic links inside --out\n"
    "  --per-entity        list every entity in the summary (default: up to 20; more\n"
    "                      are summed up per plugin with the first and farthest moved)\n"
    "  --quiet             no progress and no summary\n";

}  // namespace

int run_command(const std::vector<std::string>& argv) {
  Args args(argv, {"steps", "threads", "out", "plugin-path", "dump-state", "checkpoint", "checkpoint-every", "set"},
            {"quiet", "help", "allow-any-path", "per-entity"});
  if (args.flag("help")) {
    std::fputs(kRunHelp, stdout);
    std::fputs(kSetHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  RunPlan plan;
  plan.file = args.positionals()[0];
  plan.quiet = args.flag("quiet");
  plan.per_entity = args.flag("per-entity");
  plan.allow_any_path = args.flag("allow-any-path");
  const auto steps_opt = args.integer("steps", 0, kMaxSteps);
  const auto threads_opt = args.threads();
  plan.out_dir = args.value("out").value_or(".");
  plan.out_hint = out_hint_of(plan.out_dir.string());
  if (auto d = args.value("dump-state")) plan.dump_file = *d;  // the user's own path, as given
  if (auto c = args.value("checkpoint")) plan.checkpoint_file = *c;  // likewise
  plan.checkpoint_every = args.integer("checkpoint-every", 1, kMaxSteps).value_or(0);
  if (plan.checkpoint_every > 0 && plan.checkpoint_file.empty()) {
    throw UsageError{"--checkpoint-every needs --checkpoint FILE"};
  }
  std::optional<Simulation> sim;
  try {
    sim.emplace(load_world(args, plan.file));
    check_output_locations(sim->outputs(), sim->file(), plan.allow_any_path);  // with file:line:col, as `check` does
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s: %s\n", plan.file.c_str(), e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  if (threads_opt) sim->set_threads(*threads_opt);
  plan.target_step = steps_opt.value_or(sim->planned_steps());
  return run_world(*sim, plan, nullptr);
}

}  // namespace sixmat::cli
