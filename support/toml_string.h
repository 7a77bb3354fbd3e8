// Text as a TOML basic string ("...", with '"', '\' and control characters
// escaped): how a value given as text (a --set override, a sweep's value)
// is written into TOML that the world loader reads.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace sixmat {

inline std::string toml_basic_string(std::string_view text) {
  std::string out = "\"";
  for (unsigned char ch : text) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch < 0x20 || ch == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out + "\"";
}

}  // namespace sixmat
