// A checkpoint read from its file and checked, before the world it holds is
// built (docs/checkpoints.md): what a program resuming a run looks at first.
// Simulation::rebuild builds its world, Simulation::restore puts its state back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sixmat/export.h"

namespace sixmat {

class SIXMAT_API CheckpointFile {
 public:
  /// Throws CheckpointError (sixmat/errors.h) naming the file for
  /// one that is not a checkpoint of this format, is truncated or damaged.
  static CheckpointFile read(const std::filesystem::path& file);

  CheckpointFile(CheckpointFile&&) noexcept;
  CheckpointFile& operator=(CheckpointFile&&) noexcept;
  ~CheckpointFile();

  const std::string& name() const;        ///< the file, as named to read()
  const std::string& world_file() const;  ///< the world file's name when the run started
  const std::string& world_text() const;  ///< the world file it holds, whole
  const std::string& outputs() const;     ///< the writing program's own section
  std::int64_t step() const;              ///< steps done
  std::int64_t target_step() const;       ///< the step the run was going to

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit CheckpointFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sixmat
