// The streamed files of a run (trajectory, metrics) across checkpoints:
// their hash kept up to date as they grow, and on resume, the files found
// under --out by name, verified by length and hash, and only then cut back
// to the checkpoint (docs/checkpoints.md, "Outputs of a resumed run").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "checkpoint_bytes.h"
#include "checkpoint_outputs.h"
#include "output_folder.h"

namespace sixmat::cli {

/// FNV-1a of a file that only grows between checkpoints: each mark reads just
/// the bytes added since the last one.
class GrowingFile {
 public:
  /// `name` under `folder`; the file already holds `bytes` bytes hashing to `hash`.
  GrowingFile(const OutputFolder& folder, std::string name, std::uint64_t bytes = 0,
              std::uint64_t hash = kFnvOffset);
  ~GrowingFile();
  GrowingFile(const GrowingFile&) = delete;
  GrowingFile& operator=(const GrowingFile&) = delete;
  /// The file's mark now (writers flush after every frame or row).
  FileMark mark(std::int64_t count);

 private:
  std::string name_;
  std::string shown_;
  int fd_ = -1;
  std::uint64_t bytes_;
  std::uint64_t hash_;
};

/// What a resumed run does with the files of the run it continues.
enum class Continuation {
  Continue,  // every recorded file is there, as recorded: cut back and appended to
  Fresh,     // none is there and --out was given: fresh files start at the checkpoint
};

/// Finds each recorded file under `folder` and checks its length and hash,
/// changing nothing. Throws CheckpointError naming the file when one is
/// missing (unless all are and `out_given`), shorter, or holds other bytes.
Continuation verify_files(const OutputFolder& folder, const OutputState& state, bool out_given,
                          const std::string& checkpoint);

/// Cuts each recorded file back to its mark (after verify_files said Continue).
void cut_files(const OutputFolder& folder, const OutputState& state);

}  // namespace sixmat::cli
