// The two kinds of failure the application API reports.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sixmat/export.h"

namespace sixmat {

/// Bad input (a world file, an override, a checkpoint): every message names
/// a place (file:line:col, or entity and particle). The command line maps it
/// to exit status 2.
class SIXMAT_API InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> messages)
      : std::runtime_error(join(messages)), messages_(std::move(messages)) {}
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  static std::string join(const std::vector<std::string>& m) {
    std::string s;
    for (const std::string& line : m) s += (s.empty() ? "" : "\n") + line;
    return s;
  }
  std::vector<std::string> messages_;
};

/// A failure while stepping that names where it happened: a divergence names
/// step, entity, particle and likely cause (exit status 1).
class SIXMAT_API SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// The same with its place: the step it happened in, K for the step from
  /// K-1 steps done to K (the message's "during step K"), or K for an output
  /// read "at step K" (docs/command_line.md section 4); the
  /// entity's name and the particle's local index (-1 where no particle is named).
  SimulationError(const std::string& what, std::int64_t step, std::string entity, int particle = -1)
      : std::runtime_error(what), step_(step), entity_(std::move(entity)), particle_(particle) {}
  std::int64_t step() const { return step_; }        ///< -1 when not known
  const std::string& entity() const { return entity_; }  ///< "" when not known
  int particle() const { return particle_; }

 private:
  std::int64_t step_ = -1;
  std::string entity_;
  int particle_ = -1;
};

/// A checkpoint that cannot be used (not one, truncated, damaged, another
/// world's or plugins'); the message names the file and says why (exit 2).
class SIXMAT_API CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sixmat
