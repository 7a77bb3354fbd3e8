// What a run is asked to do (`sixmat run` and `sixmat resume` options), and
// where a resumed run picks up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint_outputs.h"

namespace sixmat::cli {

struct RunPlan {
  std::string file;                     // the world file's name, for messages and the summary
  std::filesystem::path out_dir = ".";  // --out
  std::string out_hint;                 // kept in checkpoints (OutputState::out_hint)
  std::filesystem::path dump_file;      // --dump-state ("" = none)
  std::filesystem::path checkpoint_file;  // --checkpoint ("" = none)
  std::int64_t checkpoint_every = 0;      // --checkpoint-every (0: only when the run stops)
  std::int64_t target_step = 0;           // run until world.step_count reaches it
  bool quiet = false;
  bool per_entity = false;              // --per-entity: every entity in the summary
  bool allow_any_path = false;
  std::string command = "run";    // for the lock files' note of who holds them
  bool out_given = true;          // resume: --out was given (else the checkpoint's folder)
  std::string resumed_from;       // resume: the checkpoint's name, for messages
};

/// Where a resumed run picks up its outputs (nullptr for a fresh run).
struct ResumePoint {
  OutputState outputs;                           // from the checkpoint, checked against the world
  std::vector<Eigen::Vector3d> start_centroids;  // of the run's step 0, for the summary
};

}  // namespace sixmat::cli
