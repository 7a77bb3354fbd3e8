// The formula file's grammar (docs/formulas.md section 2): a lexer and a
// recursive-descent parser with bounded sizes and a nesting limit, so any
// text, however hostile, is refused with messages and never crashes.
#pragma once

#include <string>

#include "ast.h"
#include "diagnostics.h"

namespace sixmat::formula {

/// Limits on what the parser accepts.
struct ParseLimits {
  std::size_t max_bytes = 1 << 20;     // the whole file
  std::size_t max_nodes = 200000;      // expression nodes in all
  int max_depth = 64;                  // nesting of brackets, calls and operators
  int max_height = 256;                // operations below any node (a long chain a + b + ...)
  std::size_t max_statements = 10000;  // statements in all
};

/// Parses `text`; every error goes to `diag` (the result is then incomplete).
Ast parse_formula(const std::string& text, Diagnostics& diag, const ParseLimits& limits = {});

}  // namespace sixmat::formula
