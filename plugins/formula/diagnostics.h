// Messages about a formula file: file:line:col, the message, then the line
// and a caret under the place, as the world file's messages read.
#pragma once

#include <string>
#include <vector>

#include "ast.h"

namespace sixmat::formula {

class Diagnostics {
 public:
  static constexpr std::size_t kMaxKept = 100;
  Diagnostics(std::string file, const std::string& text);
  void error(Pos at, const std::string& message);
  bool empty() const { return messages_.empty(); }
  /// Each message in full (several lines each), in the order found.
  const std::vector<std::string>& messages() const { return messages_; }
  std::size_t dropped() const { return dropped_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
  std::vector<std::string> messages_;
  std::size_t dropped_ = 0;
};

}  // namespace sixmat::formula
