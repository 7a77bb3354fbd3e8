// The output side of a checkpoint (docs/checkpoints.md): how far each
// streamed file had got at the checkpoint's step, and what the picture
// recorder held in memory, so a resumed run appends to the same files and
// ends with the same trajectory, metrics, picture and animation as a run
// that never stopped.
//
// No location is used: the files are found by their names in the world file
// under the resumed run's --out, and must have the recorded length and hash.
// The run's --out, when relative, is kept only as a hint for the message of a
// resume that finds none of them beside the checkpoint.
// Everything read back is checked against the world the checkpoint rebuilds
// before it is used (a checkpoint is input: its checksum catches accidents,
// not someone who rewrites it).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <vector>

#include "run_outputs.h"
#include "sixmat/simulation.h"
#include "terrain_contact.h"

namespace sixmat::cli {

/// How far a streamed output file had got.
struct FileMark {
  std::string name;        // the output's name in the world file ([output] trajectory = ...)
  std::uint64_t bytes = 0;  // its length
  std::int64_t count = 0;   // frames or rows in it
  std::uint64_t hash = 0;   // FNV-1a-64 of those bytes, every one of them
};

struct OutputState {
  // The section was empty: written by a program with no outputs of its own
  // (Simulation::checkpoint without them, as the Python module writes). The
  // resumed run's outputs then start afresh.
  bool none = false;
  std::int64_t checkpoint_every = 0;
  std::optional<FileMark> trajectory;
  std::optional<FileMark> metrics;
  std::optional<viz::RecorderState> recorder;
  std::vector<viz::EntityContact> contact;  // on the terrain or not, by entity
  // The run's --out as given, when relative and within its folder (no '..');
  // empty otherwise, and in checkpoints written before it was kept.
  std::string out_hint;
};

/// The --out text a checkpoint may keep as a hint: bounded, relative, no
/// '..' and no control characters; "" when `out` is none of these.
std::string out_hint_of(const std::string& out);

std::string encode_outputs(const OutputState& s);
/// Throws CheckpointError naming `name` when the section does not parse or
/// a count does not fit the bytes that hold it.
OutputState decode_outputs(const std::string& bytes, const std::string& name);

/// Throws CheckpointError naming `name` unless every mark and every part of
/// the recorder's state fits `sim` (built from the checkpoint's text) at
/// step `step`: file names equal to the world's outputs, one track per
/// entity, track lengths within the tracks, bounded counts.
void check_outputs(const OutputState& s, const Simulation& sim, const OutputDef& out, std::int64_t step,
                   const std::string& name);

}  // namespace sixmat::cli
