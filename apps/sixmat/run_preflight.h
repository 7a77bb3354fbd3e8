// What `run` and `resume` check before their first step and before any file
// is touched, so that every input problem is exit 2 with nothing changed:
// output names that leave --out, links and missing folders on the outputs'
// way, --dump-state and --checkpoint folders, another run holding the output
// folder or the checkpoint (the locks are taken here and held for the run),
// and, for a resume, the files the checkpoint continues (continued_files.h).
#pragma once

#include <memory>

#include "continued_files.h"
#include "run_lock.h"
#include "run_plan.h"
#include "world_session.h"
#include "output_folder.h"

namespace sixmat::cli {

struct Preflight {
  std::unique_ptr<OutputFolder> folder;  // --out, opened (created when missing)
  std::unique_ptr<RunLock> folder_lock, checkpoint_lock;
  Continuation continuation = Continuation::Fresh;  // what a resume does with the files
};

/// Throws InputError (with file:line:col), or OutputPathError, LockError or
/// CheckpointError naming the file: all of them bad input.
Preflight preflight(const Simulation& sim, const RunPlan& plan, const ResumePoint* resume);

/// Says so on stderr when the system started fewer threads than asked for
/// (the run goes on with the pool it has: the results are the same bits).
void warn_about_threads(const Simulation& sim);

/// Says so on stderr when the world has entities and no terrain: nothing
/// holds them up, and a first run would otherwise look like a divergence.
void warn_without_terrain(const Simulation& sim, const std::string& file);

}  // namespace sixmat::cli
