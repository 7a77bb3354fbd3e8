#include "run_preflight.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

#include "output_checks.h"

namespace sixmat::cli {

namespace {

// Beside the checkpoint, in its folder: CHECKPOINT.lock.
std::unique_ptr<RunLock> lock_checkpoint(const std::filesystem::path& file, const std::string& holder) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const int dirfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirfd < 0) throw LockError(file.string() + ": cannot open its folder to lock it");
  try {
    auto lock = std::make_unique<RunLock>(dirfd, file.filename().string() + ".lock",
                                          "the checkpoint " + file.string(), holder);
    ::close(dirfd);
    return lock;
  } catch (...) {
    ::close(dirfd);
    throw;
  }
}

// A resume without --out looks beside the checkpoint; when none of the files
// it continues is there and the run wrote them elsewhere, say where.
void refuse_elsewhere(const OutputFolder& folder, const OutputState& outputs, const std::string& checkpoint) {
  if (outputs.out_hint.empty()) return;
  bool any = false, found = false;
  for (const auto* m : {&outputs.trajectory, &outputs.metrics}) {
    if (!*m) continue;
    any = true;
    const int fd = folder.open_existing((*m)->name, false);
    if (fd >= 0) {
      found = true;
      ::close(fd);
    }
  }
  if (!any || found) return;
  const std::string& hint = outputs.out_hint;
  throw CheckpointError(folder.path().string() + " holds none of the files " + checkpoint +
                        " continues: the run wrote them with --out " + hint +
                        ", relative to the folder it ran in; resume from that folder with --out " + hint +
                        ", or with --out naming an empty folder to start fresh files");
}

}  // namespace

Preflight preflight(const Simulation& sim, const RunPlan& plan, const ResumePoint* resume) {
  Preflight pre;
  check_output_locations(sim.outputs(), sim.file(), plan.allow_any_path);
  pre.folder = std::make_unique<OutputFolder>(plan.out_dir, plan.allow_any_path);  // the checkpoint may live in it
  check_user_file(plan.dump_file, "--dump-state file");
  check_user_file(plan.checkpoint_file, "checkpoint");
  const std::string holder = lock_holder(plan.command, plan.file);
  pre.folder_lock = std::make_unique<RunLock>(pre.folder->fd(), ".sixmat.lock",
                                              "the output folder " + pre.folder->path().string(), holder);
  if (!plan.checkpoint_file.empty()) pre.checkpoint_lock = lock_checkpoint(plan.checkpoint_file, holder);
  check_outputs_writable(*pre.folder, sim.outputs());
  if (resume && !plan.out_given) refuse_elsewhere(*pre.folder, resume->outputs, plan.resumed_from);
  if (resume) pre.continuation = verify_files(*pre.folder, resume->outputs, plan.out_given, plan.resumed_from);
  return pre;
}

void warn_about_threads(const Simulation& sim) {
  const std::string shortfall = sim.thread_shortfall();
  if (shortfall.empty()) return;
  std::fprintf(stderr, "sixmat: warning: %s, at most one per core (the results are the same bits)\n",
               shortfall.c_str());
}

void warn_without_terrain(const Simulation& sim, const std::string& file) {
  if (!sim.terrains().empty() || sim.entities().empty()) return;
  std::fprintf(stderr, "sixmat: warning: %s: no terrain: the entities fall freely\n", file.c_str());
}

}  // namespace sixmat::cli
