// Bad input: every message names a place (file:line:col, or entity and
// particle). The command line maps it to exit status 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sixmat/params.h"

namespace sixmat {

class InputError : public std::runtime_error {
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

/// Collects errors while a file is read, so the user sees all of them at once.
class ErrorList {
 public:
  void add(const SourcePlace& at, const std::string& message) { messages_.push_back(at.str() + ": " + message); }
  void add_plain(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  /// Throws InputError when anything was collected.
  void throw_if_any() const {
    if (!messages_.empty()) throw InputError(messages_);
  }

 private:
  std::vector<std::string> messages_;
};

}  // namespace sixmat
