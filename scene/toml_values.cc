#include "toml_values.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace sixmat {

namespace {
std::string range_text(double lo, double hi) {
  if (std::isinf(hi) && std::isinf(lo)) return "any finite number";
  if (std::isinf(hi)) return "at least " + shortest_text(lo);
  if (std::isinf(lo)) return "at most " + shortest_text(hi);
  return "between " + shortest_text(lo) + " and " + shortest_text(hi);
}
}  // namespace

std::string shortest_text(double x) {
  char buf[64];
  // Whole numbers in full (1000000000000, not 1e+12); the rest shortest.
  const bool whole = std::isfinite(x) && std::floor(x) == x && std::fabs(x) < 1e16;
  const auto [end, ec] = whole ? std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed)
                               : std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string shown(const std::string& s) {
  constexpr std::size_t kShown = 60;
  if (s.size() <= kShown) return s;
  return s.substr(0, kShown) + "... (" + std::to_string(s.size()) + " bytes)";
}

const char* toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

namespace {

// The file a value came from: the world file, or the --set override it was
// parsed from.
const std::string& source_of(const toml::source_region& r, const std::string& file) {
  return r.path && !r.path->empty() ? *r.path : file;
}

}  // namespace

SourcePlace TomlReader::place(const toml::node& node) const {
  return {source_of(node.source(), file_), static_cast<int>(node.source().begin.line),
          static_cast<int>(node.source().begin.column)};
}

SourcePlace TomlReader::place(const toml::key& key) const {
  return {source_of(key.source(), file_), static_cast<int>(key.source().begin.line),
          static_cast<int>(key.source().begin.column)};
}

void TomlReader::reject_unknown(const toml::table& table, std::initializer_list<const char*> allowed,
                                const std::string& where) {
  for (auto&& [key, value] : table) {
    bool known = false;
    for (const char* a : allowed) known = known || key.str() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    errors_.add(place(key), "unknown key '" + shown(std::string(key.str())) + "' in " + where +
                                " (known keys: " + list + ")");
  }
}

void TomlReader::wrong_type(const toml::node& node, const std::string& key, const char* expected) {
  errors_.add(place(node), "'" + key + "' must be " + expected + ", not " + toml_type_name(node));
}

std::optional<double> TomlReader::number(const toml::node& node, const std::string& key, double lo,
                                         double hi) {
  double x;
  if (auto i = node.as_integer()) {
    x = static_cast<double>(i->get());
  } else if (auto f = node.as_floating_point()) {
    x = f->get();
  } else {
    wrong_type(node, key, "a number");
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    errors_.add(place(node), "'" + key + "' must be a finite number, not " + shortest_text(x));
    return std::nullopt;
  }
  if (x < lo || x > hi) {
    errors_.add(place(node), "'" + key + "' = " + shortest_text(x) + " is out of range: it must be " +
                                 range_text(lo, hi));
    return std::nullopt;
  }
  return x;
}

std::optional<double> TomlReader::positive(const toml::node& node, const std::string& key, double hi) {
  auto x = number(node, key, -std::numeric_limits<double>::infinity(), hi);
  if (x && !(*x > 0.0)) {
    errors_.add(place(node), "'" + key + "' must be positive, not " + shortest_text(*x));
    return std::nullopt;
  }
  return x;
}

std::optional<long long> TomlReader::integer(const toml::node& node, const std::string& key,
                                             long long lo, long long hi) {
  auto i = node.as_integer();
  if (!i) {
    wrong_type(node, key, "an integer");
    return std::nullopt;
  }
  const long long x = i->get();
  if (x < lo || x > hi) {
    errors_.add(place(node), "'" + key + "' = " + std::to_string(x) + " is out of range: it must be " +
                                 range_text(static_cast<double>(lo), static_cast<double>(hi)));
    return std::nullopt;
  }
  return x;
}

std::optional<bool> TomlReader::boolean(const toml::node& node, const std::string& key) {
  if (auto b = node.as_boolean()) return b->get();
  wrong_type(node, key, "a boolean (true or false)");
  return std::nullopt;
}

std::optional<std::string> TomlReader::string(const toml::node& node, const std::string& key) {
  if (auto s = node.as_string()) return s->get();
  wrong_type(node, key, "a string");
  return std::nullopt;
}

std::optional<std::vector<double>> TomlReader::numbers(const toml::node& node, const std::string& key,
                                                       std::size_t length, double lo, double hi) {
  auto arr = node.as_array();
  if (!arr) {
    wrong_type(node, key, ("an array of " + std::to_string(length) + " numbers").c_str());
    return std::nullopt;
  }
  if (arr->size() != length) {
    errors_.add(place(node), "'" + key + "' must have " + std::to_string(length) + " elements, not " +
                                 std::to_string(arr->size()));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t k = 0; k < length; ++k) {
    auto x = number(*arr->get(k), key + "[" + std::to_string(k) + "]", lo, hi);
    ok = ok && x.has_value();
    out.push_back(x.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<ParamValue> TomlReader::param(const toml::node& node, const std::string& key,
                                            const ParamSpec& spec) {
  ParamValue v;
  v.type = spec.type;
  v.place = place(node);
  switch (spec.type) {
    case ParamType::Number: {
      auto x = number(node, key, spec.min, spec.max);
      if (!x) return std::nullopt;
      v.number = *x;
      break;
    }
    case ParamType::Integer: {
      const double lo = std::max(spec.min, -9.0e15), hi = std::min(spec.max, 9.0e15);
      auto x = integer(node, key, static_cast<long long>(std::ceil(lo)), static_cast<long long>(std::floor(hi)));
      if (!x) return std::nullopt;
      v.number = static_cast<double>(*x);
      break;
    }
    case ParamType::Boolean: {
      auto b = boolean(node, key);
      if (!b) return std::nullopt;
      v.number = *b ? 1.0 : 0.0;
      break;
    }
    case ParamType::String: {
      auto s = string(node, key);
      if (!s) return std::nullopt;
      const std::string choices = spec.choices ? spec.choices : "";
      if (!choices.empty()) {
        bool found = false;
        std::stringstream ss(choices);
        std::string item;
        while (std::getline(ss, item, '|')) found = found || item == *s;
        if (!found) {
          std::string list = choices;
          for (char& ch : list) if (ch == '|') ch = ',';
          errors_.add(v.place, "'" + key + "' = \"" + shown(*s) + "\" is not one of: " + list);
          return std::nullopt;
        }
      }
      v.text = *s;
      break;
    }
    case ParamType::List: {
      auto xs = numbers(node, key, spec.list_length, spec.min, spec.max);
      if (!xs) return std::nullopt;
      v.list = *xs;
      break;
    }
    default:
      errors_.add(v.place, "'" + key + "' has a declared type this sixmat does not know");
      return std::nullopt;
  }
  return v;
}

}  // namespace sixmat
