// `sixmat resume CHECKPOINT`: rebuild the world from the text the checkpoint
// holds, check that plugins and rebuilt state are the ones that wrote it, put
// back p, v, m and the step, and go on with run_world (docs/checkpoints.md).
#include <cstdio>
#include <optional>

#include "output_checks.h"
#include "run_summary.h"
#include "run_world.h"
#include "bounded_read.h"
#include "checkpoint_bytes.h"
#include "sixmat/checkpoint_file.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

const char* kResumeHelp =
    "usage: sixmat resume CHECKPOINT [options]\n"
    "\n"
    "Goes on with a run from a checkpoint written by `sixmat run --checkpoint`.\n"
    "The result is bit for bit the one the run would have reached without\n"
    "stopping. Its trajectory and metrics files are cut back to where they were\n"
    "at the checkpoint and continued; pictures and animations include the whole\n"
    "run. A checkpoint from other plugins, or a truncated or damaged one, is\n"
    "refused (exit 2). Resuming a run that has finished changes nothing.\n"
    "\n"
    "  --steps N           run until N steps are done in all, counted from the run's\n"
    "                      start as `run --steps` counts them (default: the step the\n"
    "                      run was going to). N below the checkpoint's step is refused;\n"
    "                      N equal to it has nothing to do\n"
    "  --more-steps N      run N steps further than the checkpoint's step\n"
    "  --threads K         threads (0 = automatic: every core, at most one per 384\n"
    "                      moving particles; default: [simulation] threads)\n"
    "  --out DIR           output folder (default: the folder CHECKPOINT is in). Its\n"
    "                      trajectory and metrics, found by name, must be the ones\n"
    "                      the checkpoint continues (length and hash), or the resume\n"
    "                      is refused and nothing changes. A folder given with --out\n"
    "                      that holds none of them gets fresh files from the checkpoint\n"
    "  --world FILE        refuse unless FILE is the world the checkpoint was written for\n"
    "  --checkpoint FILE   where to write further checkpoints (default: CHECKPOINT)\n"
    "  --checkpoint-every K  every K steps (default: the run's interval)\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --dump-state FILE   write the final state of every moving particle as CSV\n"
    "  --allow-any-path    let output paths be absolute or contain '..'\n"
    "  --per-entity        list every entity in the summary (default: up to 20)\n"
    "  --quiet             no progress and no summary\n";

// First line where two texts differ (1-based).
int first_different_line(const std::string& a, const std::string& b) {
  int line = 1;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k] != b[k]) return line;
    if (a[k] == '\n') ++line;
  }
  return line;
}

}  // namespace

int resume_command(const std::vector<std::string>& argv) {
  Args args(argv,
            {"steps", "more-steps", "threads", "out", "plugin-path", "dump-state", "checkpoint", "checkpoint-every",
             "world"},
            {"quiet", "help", "allow-any-path", "per-entity"});
  if (args.flag("help")) {
    std::fputs(kResumeHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one checkpoint file"};
  const std::string name = args.positionals()[0];
  const auto steps_opt = args.integer("steps", 0, kMaxSteps);
  const auto more_opt = args.integer("more-steps", 0, kMaxSteps);
  if (steps_opt && more_opt) throw UsageError{"give --steps (the step to end at) or --more-steps, not both"};
  const auto threads_opt = args.threads();
  const auto every_opt = args.integer("checkpoint-every", 1, kMaxSteps);

  std::optional<Simulation> sim;
  ResumePoint resume;
  RunPlan plan;
  plan.allow_any_path = args.flag("allow-any-path");
  try {
    const CheckpointFile ck = CheckpointFile::read(name);
    resume.outputs = decode_outputs(ck.outputs(), name);
    if (auto world_file = args.value("world")) {
      std::string text;
      try {
        text = read_bounded_file(*world_file, kMaxWorldBytes, "the world file");
      } catch (const FileReadError& e) {
        throw CheckpointError(e.what());
      }
      if (text != ck.world_text()) {
        throw CheckpointError(name + ": was written for another world: " + *world_file +
                              " differs from the world it holds (" + ck.world_file() +
                              ") from line " +
                              std::to_string(first_different_line(text, ck.world_text())) + " on");
      }
    }
    sim.emplace(Simulation::rebuild(ck, load_options(args)));
    // The world's output names come from the checkpoint: they stay under
    // --out as a world file's would, unless this command line allows more.
    check_output_locations(sim->outputs(), sim->file(), plan.allow_any_path);
    resume.start_centroids = entity_centroids(*sim);  // step 0, as built
    sim->restore(ck);
    check_outputs(resume.outputs, *sim, sim->outputs(), ck.step(), name);
    plan.file = ck.world_file();
    if (more_opt && *more_opt > kMaxSteps - ck.step()) {
      throw UsageError{"--more-steps " + std::to_string(*more_opt) + " from step " + std::to_string(ck.step()) +
                       " goes past the largest step count, " + std::to_string(kMaxSteps)};
    }
    // --steps is the step count the run ends at, as for `run` (docs/command_line.md).
    if (steps_opt && *steps_opt < ck.step()) {
      throw UsageError{"--steps " + std::to_string(*steps_opt) + " is before the checkpoint's step " +
                       std::to_string(ck.step()) + " (" + std::to_string(ck.step()) +
                       " steps done): --steps is the step count the run ends at; "
                       "use --more-steps N to run N steps further"};
    }
    plan.target_step = steps_opt  ? *steps_opt
                       : more_opt ? ck.step() + *more_opt
                                  : std::max(ck.target_step(), ck.step());
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "sixmat: error: %s: the world it holds is refused:\n", name.c_str());
    print_input_error(e);
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s: %s\n", name.c_str(), e.what());
    return kBadInput;
  }
  plan.quiet = args.flag("quiet");
  plan.per_entity = args.flag("per-entity");
  plan.command = "resume";
  plan.resumed_from = name;
  // Never where the checkpoint says: --out, or the folder the checkpoint is
  // in (a run folder holding its checkpoint resumes wherever it was copied).
  plan.out_given = args.value("out").has_value();
  plan.out_dir = plan.out_given ? std::filesystem::path(*args.value("out"))
                                : std::filesystem::absolute(name).parent_path();
  // Without --out the files stay beside the checkpoint: no hint is needed.
  if (plan.out_given) plan.out_hint = out_hint_of(plan.out_dir.string());
  if (auto d = args.value("dump-state")) plan.dump_file = *d;
  // Further checkpoints replace the one resumed.
  plan.checkpoint_file = args.value("checkpoint").value_or(name);
  plan.checkpoint_every = every_opt.value_or(resume.outputs.checkpoint_every);
  if (threads_opt) sim->set_threads(*threads_opt);
  return run_world(*sim, plan, &resume);
}

}  // namespace sixmat::cli
