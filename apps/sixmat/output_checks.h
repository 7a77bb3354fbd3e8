// The checks of a run's outputs made before its first step, shared by `run`,
// `resume` and `check` (so that check refuses what run would): names that
// leave --out (absolute, '..') refused at their file:line:col unless
// --allow-any-path; then, once --out is known, every output (frames folders
// and plots included) writable there without a link on the way, and the
// user's own --dump-state and --checkpoint files writable where they are.
#pragma once

#include <filesystem>
#include <string>

#include "output_folder.h"
#include "error_list.h"
#include "sixmat/world_outputs.h"

namespace sixmat::cli {

/// Throws InputError naming file:line:col for an output name that is
/// absolute or climbs out with '..', unless allow_any; `world_file` is
/// the place of a name whose own place the table does not know.
void check_output_locations(const OutputDef& out, const std::string& world_file, bool allow_any);

/// Throws OutputPathError unless every output of `out` can be written under `folder`.
void check_outputs_writable(const OutputFolder& folder, const OutputDef& out);

/// Throws OutputPathError unless `file` (`what`: "checkpoint", "--dump-state file") can be written:
/// its folder exists and is writable, and it is not a folder itself.
void check_user_file(const std::filesystem::path& file, const std::string& what);

}  // namespace sixmat::cli
