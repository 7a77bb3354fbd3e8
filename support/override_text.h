// Override text, the one form every door hands the world loader a key in
// (`--set KEY=VALUE`, Python's set={...}, a sweep's set and [[vary]]):
// "KEY=VALUE" split, and a TOML value written back as TOML text, so that a
// sweep's run is `sixmat run --set ...` bit for bit. The loader
// (scene/overrides.h) puts them into the world and checks the keys.
#pragma once

#include <string>
#include <toml++/toml.h>
#include <utility>

namespace sixmat {

/// "KEY=VALUE" split at the first '='; throws InputError without one or
/// with an empty key.
std::pair<std::string, std::string> parse_override(const std::string& text);

/// Integers as written, floats by their shortest round-trip digits (always
/// with a '.' or an exponent, so they stay floats), strings quoted, arrays
/// and inline tables element by element.
std::string toml_text(const toml::node& node);
/// A float as toml_text writes it.
std::string float_text(double x);

}  // namespace sixmat
