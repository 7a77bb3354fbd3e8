// Typed reads of TOML values that carry their source place, and the check
// that a table holds no key we do not know (toml++ accepts any key).
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "error_list.h"
#include "sixmat/params.h"

namespace sixmat {

/// The shortest text that reads back to the same double (0.24999999999999997,
/// not 0.25), so a message never shows a value inside a range it is outside.
std::string shortest_text(double x);

class TomlReader {
 public:
  TomlReader(std::string file, ErrorList& errors) : file_(std::move(file)), errors_(errors) {}

  SourcePlace place(const toml::node& node) const;
  SourcePlace place(const toml::key& key) const;
  const std::string& file() const { return file_; }
  ErrorList& errors() { return errors_; }

  /// Reports every key of `table` not in `allowed` (with the allowed ones listed).
  void reject_unknown(const toml::table& table, std::initializer_list<const char*> allowed,
                      const std::string& where);

  /// Finite number (integer or float) in [lo, hi]; reports and returns nullopt otherwise.
  std::optional<double> number(const toml::node& node, const std::string& key, double lo, double hi);
  /// Finite number in (0, hi].
  std::optional<double> positive(const toml::node& node, const std::string& key, double hi);
  /// Integer in [lo, hi].
  std::optional<long long> integer(const toml::node& node, const std::string& key, long long lo,
                                   long long hi);
  std::optional<bool> boolean(const toml::node& node, const std::string& key);
  std::optional<std::string> string(const toml::node& node, const std::string& key);
  /// Array of exactly `length` finite numbers, each in [lo, hi].
  std::optional<std::vector<double>> numbers(const toml::node& node, const std::string& key,
                                             std::size_t length, double lo, double hi);

  /// A plugin parameter checked against its declaration.
  std::optional<ParamValue> param(const toml::node& node, const std::string& key, const ParamSpec& spec);

 private:
  void wrong_type(const toml::node& node, const std::string& key, const char* expected);
  std::string file_;
  ErrorList& errors_;
};

/// `s` as a message quotes it: a key or value of megabytes is cut to its start
/// and its length.
std::string shown(const std::string& s);

/// "a number", "a string"... for messages.
const char* toml_type_name(const toml::node& node);

}  // namespace sixmat
