#include "load_failure_text.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace sixmat {

namespace {

bool mangled_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '$';
}

// The demangled name of `symbol`, or `symbol` itself when it is none.
std::string demangled(const std::string& symbol) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> out(
      abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status), std::free);
  return status == 0 && out ? std::string(out.get()) : symbol;
}

}  // namespace

std::string load_failure_text(const std::string& dlerror_text, const std::string& file) {
  std::string text = dlerror_text;
  if (text.compare(0, file.size() + 2, file + ": ") == 0) text.erase(0, file.size() + 2);
  std::string out;
  for (std::size_t k = 0; k < text.size();) {
    const bool starts = text.compare(k, 2, "_Z") == 0 && (k == 0 || !mangled_char(text[k - 1]));
    if (!starts) {
      out += text[k++];
      continue;
    }
    std::size_t end = k;
    while (end < text.size() && mangled_char(text[end])) ++end;
    out += demangled(text.substr(k, end - k));
    k = end;
  }
  return out;
}

}  // namespace sixmat
