// A formula file as parsed (docs/formulas.md): its statements and the
// expression trees they hold, every node with the place it was written.
#pragma once

#include <string>
#include <vector>

namespace sixmat::formula {

/// 1-based line and column of a place in the formula file.
struct Pos {
  int line = 0;
  int col = 0;
};

enum class AstKind {
  Number,     // number
  String,     // text: "paper"
  Name,       // text: a name
  Call,       // text(kids...)
  Vector,     // (kids[0], kids[1], kids[2])
  Neg,        // -kids[0]
  Not,        // not kids[0]
  Binary,     // kids[0] op kids[1], op one of + - * / (text "and", "or" for those)
  Compare,    // kids[0] ops[0] kids[1] ops[1] kids[2] ...: a chain of comparisons
  Cond,       // kids[0] ? kids[1] : kids[2]
  Bracket,    // <kids[0]>: 1 where the condition holds, 0 elsewhere
  Abs,        // |kids[0]|: the length of a vector, the absolute value of a number
  Component,  // kids[0].x (number: 0, 1, 2)
  Reduce,     // text(var = kids[0]..kids[1], kids[2]): sum, min, max, argmin, argmax
};

struct AstNode {
  AstKind kind = AstKind::Number;
  Pos pos;
  double number = 0.0;
  std::string text;              // name, string, call name, reducer, "and"/"or"
  std::string var;               // Reduce: the bound index
  char op = 0;                   // Binary: '+', '-', '*', '/', '&' (and), '|' (or)
  std::vector<std::string> ops;  // Compare: "<", "<=", ">", ">=", "=", "!="
  std::vector<int> kids;
};

/// A declared key (the ParamSpec of a C++ plugin, written in the file).
struct KeyDecl {
  std::string name;
  Pos pos;
  std::string type;  // number, integer, boolean, string
  double default_number = 0.0;
  std::string default_string;
  bool has_range = false;
  double min = 0.0, max = 0.0;
  std::string choices, unit, help;
};

/// One statement: `what [part] = expr`, or a key or the version.
struct Statement {
  std::string what;  // count, part, let, observe, p0, m0, d, memory_is_position, b, c, c_other, R, M
  Pos pos;
  std::string name;  // part, let and observe: the name defined
  std::string part;  // rules: the part the rule is for ("" for every particle)
  Pos part_pos;
  int expr = -1;
};

/// The whole file: nodes are indexed by the statements' expr and by kids.
struct Ast {
  std::vector<AstNode> nodes;
  std::vector<Statement> statements;
  std::vector<KeyDecl> keys;
  std::string version = "1.0.0";
};

}  // namespace sixmat::formula
