#include "override_text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "error_list.h"
#include "toml_string.h"

namespace sixmat {

std::pair<std::string, std::string> parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    // A text of megabytes is cut to its start and its length.
    const std::string shown = text.size() <= 60 ? text : text.substr(0, 60) + "... (" + std::to_string(text.size()) + " bytes)";
    throw InputError({std::string(kOverridePrefix) + shown +
                      ": expected KEY=VALUE (for example simulation.time_step=0.005)"});
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string float_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, ec == std::errc() ? end : buf);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {

bool bare_key(const std::string& k) {
  if (k.empty()) return false;
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

}  // namespace

std::string toml_text(const toml::node& node) {
  if (auto i = node.as_integer()) return std::to_string(i->get());
  if (auto f = node.as_floating_point()) return float_text(f->get());
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  if (auto s = node.as_string()) return toml_basic_string(s->get());
  if (auto a = node.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + toml_text(*a->get(k));
    return out + "]";
  }
  if (auto t = node.as_table()) {
    std::string out = "{";
    bool first = true;
    for (auto&& [key, value] : *t) {
      const std::string k(key.str());
      out += std::string(first ? " " : ", ") + (bare_key(k) ? k : toml_basic_string(k)) + " = " + toml_text(value);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;  // dates and times: as toml++ writes them
  node.visit([&](auto&& v) { os << v; });
  return os.str();
}

}  // namespace sixmat
