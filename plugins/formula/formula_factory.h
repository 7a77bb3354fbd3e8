// A formula file as an entity the world loader can make (entity_factory.h):
// its keys (the file's `file` key and every declared key) and a create that
// compiles the formulas for the checked values.
#pragma once

#include <string>
#include <vector>

#include "sixmat/entity_factory.h"

namespace sixmat::formula {

/// The plugin name a world file gives a formula entity.
inline constexpr const char* kFormulaPlugin = "formula";

/// Largest formula file read.
inline constexpr std::size_t kMaxFormulaBytes = 1 << 20;

/// Parses `text` (named `file` in messages) and compiles it with the
/// declared defaults. On success fills `out` and returns true; otherwise
/// `errors` holds every message (file:line:col, the line, a caret).
bool make_formula_factory(const std::string& file, const std::string& text, EntityFactory& out,
                          std::vector<std::string>& errors);

}  // namespace sixmat::formula
