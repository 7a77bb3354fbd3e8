// Key overrides (`--set KEY=VALUE`, LoadOptions::set): a value put into the
// parsed world file at the key's path before anything is checked, so the
// override meets the same checks and messages as the file's own keys.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "override_text.h"  // parse_override

namespace sixmat {

using Overrides = std::vector<std::pair<std::string, std::string>>;

/// Puts each override into `root`. A key is addressed by its path:
/// simulation.<key>, output.<key>, entity.<name>.<key> (the [[entity]] table
/// with that name), terrain.<index or name>.<key>; deeper parts name nested
/// tables (entity.worm.jitter.seed) or array elements by index
/// (entity.roller.position.0). The value is TOML ("5.0", "[1, 0, 0]",
/// "\"flat\""); a value that is not TOML is taken as a string. The nodes
/// put in have the override as their source, "--set KEY=VALUE", so the
/// reader's messages name it. Throws InputError (every bad override, each
/// named) for a path that names nothing the file can hold.
void apply_overrides(toml::table& root, const Overrides& overrides);

/// How messages name an override: "--set KEY=VALUE" (long parts cut;
/// support/error_list.h's kOverridePrefix).
std::string override_source(const std::string& key, const std::string& value);

}  // namespace sixmat
