// Turns a parsed formula file into a Program for one set of key values:
// names resolved, types checked (number, vector, condition), indices and
// divisors bounded, constants folded, each particle given its rules. Every
// error goes to the Diagnostics with its place; nothing is evaluated with
// the state until the Program is complete.
#pragma once

#include <map>
#include <string>

#include "ast.h"
#include "diagnostics.h"
#include "program.h"

namespace sixmat::formula {

/// The value of each declared key (a number for number, integer and
/// boolean keys; a text for string keys).
struct KeyValues {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
};

/// The declared defaults of `ast`'s keys.
KeyValues default_key_values(const Ast& ast);

/// Largest particle count a formula entity may declare.
inline constexpr int kMaxFormulaParticles = 1000000;

/// Compiles `ast`; false (with diagnostics) when anything is wrong.
bool compile_formula(const Ast& ast, const KeyValues& keys, Diagnostics& diag, Program& out);

/// Checks the declarations of keys alone (names, types, ranges, defaults).
void check_key_declarations(const Ast& ast, Diagnostics& diag);

}  // namespace sixmat::formula
