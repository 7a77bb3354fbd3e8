// Bad input collected while a file is read, every error at once (InputError: sixmat/errors.h).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sixmat/errors.h"
#include "sixmat/params.h"

namespace sixmat {

/// The file of a place that is a `--set KEY=VALUE` override (overrides.h):
/// one line, so its messages name the override without line:col.
inline constexpr const char* kOverridePrefix = "--set ";
inline bool is_override_source(const std::string& file) { return file.rfind(kOverridePrefix, 0) == 0; }
inline std::string place_text(const SourcePlace& at) { return is_override_source(at.file) ? at.file : at.str(); }

/// Collects errors while a file is read, so the user sees all of them at once
/// (the first kMaxShown; a file of a million mistakes gets a count of the rest).
class ErrorList {
 public:
  static constexpr std::size_t kMaxShown = 100;
  void add(const SourcePlace& at, const std::string& message) { keep(place_text(at) + ": " + message); }
  void add_plain(const std::string& message) { keep(message); }
  bool empty() const { return messages_.empty(); }
  /// Throws InputError when anything was collected.
  void throw_if_any() const {
    if (messages_.empty()) return;
    std::vector<std::string> shown = messages_;
    if (dropped_ > 0) shown.back() += " (and " + std::to_string(dropped_) + " more errors after this one)";
    throw InputError(std::move(shown));
  }

 private:
  void keep(std::string message) {
    if (messages_.size() < kMaxShown) messages_.push_back(std::move(message));
    else ++dropped_;
  }
  std::vector<std::string> messages_;
  std::size_t dropped_ = 0;
};

}  // namespace sixmat
