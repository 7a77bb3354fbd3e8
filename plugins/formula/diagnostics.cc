#include "diagnostics.h"

#include <set>

namespace sixmat::formula {

Diagnostics::Diagnostics(std::string file, const std::string& text) : file_(std::move(file)) {
  std::string line;
  for (char ch : text) {
    if (ch == '\n') {
      lines_.push_back(line);
      line.clear();
    } else {
      line += ch;
    }
  }
  lines_.push_back(line);
}

void Diagnostics::error(Pos at, const std::string& message) {
  std::string m = file_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.col) + ": " + message;
  if (at.line >= 1 && static_cast<std::size_t>(at.line) <= lines_.size()) {
    // The line as written (tabs kept, so the caret lines up), at most 200 characters.
    std::string shown = lines_[static_cast<std::size_t>(at.line) - 1].substr(0, 200);
    std::string caret;
    for (int k = 1; k < at.col && static_cast<std::size_t>(k) <= shown.size(); ++k) {
      caret += shown[static_cast<std::size_t>(k) - 1] == '\t' ? '\t' : ' ';
    }
    for (char& ch : shown) {
      if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t') ch = ' ';
    }
    m += "\n    " + shown + "\n    " + caret + "^";
  }
  for (const std::string& old : messages_) {
    if (old == m) return;  // the same place and message reached twice (a let used twice)
  }
  if (messages_.size() < kMaxKept) messages_.push_back(std::move(m));
  else ++dropped_;
}

}  // namespace sixmat::formula
