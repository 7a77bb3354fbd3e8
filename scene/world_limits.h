// The raw text of a world file checked against its limits
// (sixmat/world_limits.h) before toml++ reads it.
#pragma once

#include <string>

#include "error_list.h"
#include "sixmat/world_limits.h"

namespace sixmat {

/// Looks at the raw text before toml++ does: refuses a file over
/// `limits.world_bytes`, a dotted key of more than kMaxKeyParts parts and
/// arrays or inline tables nested deeper than kMaxValueNesting. Strings and
/// comments are skipped, so a dot or bracket inside them counts for nothing.
/// Throws InputError naming file:line:col.
void check_world_text(const std::string& text, const std::string& source_name,
                      const LoadLimits& limits);

}  // namespace sixmat
