// The one map from a failure to the command's exit status
// (docs/command_line.md): 2 for bad input the user can fix (a world or
// sweep file, an override, a checkpoint, an output path, a folder another
// run holds, a file that cannot be read within its limits), 1 for a failure
// while running, 130 for an interrupted run.
#pragma once

#include <exception>

namespace sixmat {

enum ExitStatus : int {
  kExitOk = 0,
  kExitRuntimeFailure = 1,
  kExitBadInput = 2,
  kExitInterrupted = 130
};

/// kExitBadInput for InputError, CheckpointError, OutputPathError,
/// LockError and FileReadError; kExitRuntimeFailure for anything else
/// (SimulationError, a failing write).
int exit_code_of(const std::exception& e);

}  // namespace sixmat
