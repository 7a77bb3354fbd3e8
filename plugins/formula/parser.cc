#include "parser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

namespace sixmat::formula {

namespace {

enum class Tok { Number, String, Name, Punct, Newline, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  double number = 0.0;
  Pos pos;
};

// Two-character operators first, then one-character ones.
const char* const kPuncts[] = {"<=", ">=", "==", "!=", "..", "+", "-", "*", "/", "(", ")", ",", "<",
                               ">",  "=",  "?",  ":",  ".",  "|", "[", "]"};

class Lexer {
 public:
  Lexer(const std::string& text, Diagnostics& diag) : s_(text), diag_(diag) {}

  std::vector<Token> run(std::size_t max_tokens) {
    std::vector<Token> out;
    int depth = 0;  // ( and [ open: newlines inside do not end a statement
    while (true) {
      skip_space_and_comments();
      Token t;
      t.pos = {line_, col_};
      if (at_ >= s_.size()) {
        t.kind = Tok::End;
        out.push_back(t);
        return out;
      }
      if (out.size() >= max_tokens) {
        diag_.error(t.pos, "the file has more than " + std::to_string(max_tokens) + " tokens");
        out.push_back({Tok::End, "", 0.0, t.pos});
        return out;
      }
      const char ch = s_[at_];
      if (ch == '\n') {
        advance();
        if (depth == 0 && !continues()) {
          t.kind = Tok::Newline;
          out.push_back(t);
        }
        continue;
      }
      if (std::isdigit(static_cast<unsigned char>(ch)) ||
          (ch == '.' && at_ + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_ + 1])))) {
        t.kind = Tok::Number;
        t.number = number();
        out.push_back(t);
        continue;
      }
      if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
        t.kind = Tok::Name;
        while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) || s_[at_] == '_')) {
          t.text += s_[at_];
          advance();
        }
        if (t.text.size() > 64) diag_.error(t.pos, "a name longer than 64 characters");
        out.push_back(t);
        continue;
      }
      if (ch == '"') {
        t.kind = Tok::String;
        advance();
        while (at_ < s_.size() && s_[at_] != '"' && s_[at_] != '\n') {
          t.text += s_[at_];
          advance();
        }
        if (at_ >= s_.size() || s_[at_] != '"') {
          diag_.error(t.pos, "a string without its closing '\"'");
        } else {
          advance();
        }
        out.push_back(t);
        continue;
      }
      bool matched = false;
      for (const char* p : kPuncts) {
        const std::size_t n = std::char_traits<char>::length(p);
        if (s_.compare(at_, n, p) == 0) {
          t.kind = Tok::Punct;
          t.text = p;
          for (std::size_t k = 0; k < n; ++k) advance();
          if (t.text == "(" || t.text == "[") ++depth;
          if ((t.text == ")" || t.text == "]") && depth > 0) --depth;
          out.push_back(t);
          matched = true;
          break;
        }
      }
      if (!matched) {
        const unsigned char u = static_cast<unsigned char>(ch);
        diag_.error(t.pos, u >= 0x20 && u < 0x7f ? std::string("unexpected character '") + ch + "'"
                                                  : "unexpected byte " + std::to_string(u));
        advance();
      }
    }
  }

 private:
  void advance() {
    if (s_[at_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++at_;
  }
  // An indented line with something on it continues the statement above.
  bool continues() const {
    std::size_t k = at_;
    if (k >= s_.size() || (s_[k] != ' ' && s_[k] != '\t')) return false;
    while (k < s_.size() && (s_[k] == ' ' || s_[k] == '\t' || s_[k] == '\r')) ++k;
    return k < s_.size() && s_[k] != '\n' && s_[k] != '#';
  }
  void skip_space_and_comments() {
    while (at_ < s_.size()) {
      const char ch = s_[at_];
      if (ch == ' ' || ch == '\t' || ch == '\r') {
        advance();
      } else if (ch == '#') {
        while (at_ < s_.size() && s_[at_] != '\n') advance();
      } else {
        return;
      }
    }
  }
  // Digits, an optional fraction (not the start of ".."), an optional exponent.
  double number() {
    const std::size_t start = at_;
    auto digits = [&] {
      while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) advance();
    };
    digits();
    if (at_ < s_.size() && s_[at_] == '.' && !(at_ + 1 < s_.size() && s_[at_ + 1] == '.')) {
      advance();
      digits();
    }
    if (at_ < s_.size() && (s_[at_] == 'e' || s_[at_] == 'E')) {
      const std::size_t save = at_;
      const int save_col = col_;
      advance();
      if (at_ < s_.size() && (s_[at_] == '+' || s_[at_] == '-')) advance();
      if (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) {
        digits();
      } else {
        at_ = save;
        col_ = save_col;
      }
    }
    const std::string text = s_.substr(start, at_ - start);
    return std::strtod(text.c_str(), nullptr);
  }

  const std::string& s_;
  Diagnostics& diag_;
  std::size_t at_ = 0;
  int line_ = 1, col_ = 1;
};

const std::set<std::string> kReducers = {"sum", "min", "max", "argmin", "argmax"};
const std::set<std::string> kRuleWords = {"p0", "m0", "d", "memory_is_position", "b", "c", "c_other", "R", "M"};

// Thrown to leave a statement after its first syntax error (reported already).
struct Abandon {};

class Parser {
 public:
  Parser(std::vector<Token> tokens, Diagnostics& diag, const ParseLimits& limits)
      : t_(std::move(tokens)), diag_(diag), limits_(limits) {}

  Ast run() {
    while (peek().kind != Tok::End) {
      if (peek().kind == Tok::Newline) {
        ++at_;
        continue;
      }
      if (ast_.statements.size() + ast_.keys.size() >= limits_.max_statements) {
        diag_.error(peek().pos, "the file has more than " + std::to_string(limits_.max_statements) + " statements");
        break;
      }
      try {
        statement();
        if (is(")") || is("]")) fail(peek().pos, "unbalanced bracket: no '" + std::string(is(")") ? "(" : "[") + "' opens this '" + peek().text + "'");
        if (peek().kind != Tok::Newline && peek().kind != Tok::End) {
          fail(peek().pos, "expected the end of the statement, found " + describe(peek()) + " (a missing operator?)");
        }
      } catch (const Abandon&) {
        while (peek().kind != Tok::Newline && peek().kind != Tok::End) ++at_;
      }
      if (aborted_) break;
    }
    return std::move(ast_);
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    return t_[std::min(at_ + ahead, t_.size() - 1)];
  }
  bool is(const char* punct, std::size_t ahead = 0) const {
    return peek(ahead).kind == Tok::Punct && peek(ahead).text == punct;
  }
  bool is_word(const char* word) const { return peek().kind == Tok::Name && peek().text == word; }
  [[noreturn]] void fail(Pos at, const std::string& message) {
    diag_.error(at, message);
    throw Abandon{};
  }
  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::Number: return "a number";
      case Tok::String: return "a string";
      case Tok::Name: return "'" + t.text + "'";
      case Tok::Punct: return "'" + t.text + "'";
      case Tok::Newline: return "the end of the line";
      case Tok::End: return "the end of the file";
    }
    return "?";
  }
  void expect(const char* punct, const char* why) {
    if (!is(punct)) fail(peek().pos, std::string("expected '") + punct + "' " + why + ", found " + describe(peek()));
    ++at_;
  }
  // The closing bracket of one opened at `opened`.
  void close(const char* closer, Pos opened, const char* why) {
    if (is(closer)) {
      ++at_;
      return;
    }
    // The end, or a line that starts a new statement (column 1): the
    // bracket was never closed.
    if (peek().kind == Tok::End || peek().kind == Tok::Newline || (peek().pos.col == 1 && peek().pos.line > opened.line)) {
      fail(opened, std::string("unbalanced bracket: this is never closed by '") + closer + "'");
    }
    fail(peek().pos, std::string("expected '") + closer + "' " + why + ", found " + describe(peek()));
  }
  std::string name(const char* what) {
    if (peek().kind != Tok::Name) fail(peek().pos, std::string("expected ") + what + ", found " + describe(peek()));
    return t_[at_++].text;
  }

  void statement() {
    const Token& first = peek();
    if (first.kind != Tok::Name) fail(first.pos, "a statement starts with a word (count, key, part, let, R...), found " + describe(first));
    const std::string word = first.text;
    const Pos pos = first.pos;
    ++at_;
    if (word == "version") {
      if (peek().kind != Tok::String) fail(peek().pos, "expected the version as a string: version \"1.0.0\"");
      ast_.version = t_[at_++].text;
      return;
    }
    if (word == "key") return key(pos);
    Statement s;
    s.what = word;
    s.pos = pos;
    if (word == "part" || word == "let" || word == "observe") {
      s.part_pos = peek().pos;
      s.name = name("a name");
    } else if (kRuleWords.count(word)) {
      if (peek().kind == Tok::Name) {
        s.part_pos = peek().pos;
        s.part = t_[at_++].text;
      }
    } else if (word != "count") {
      fail(pos, "unknown statement '" + word +
                    "' (count, key, part, p0, m0, d, memory_is_position, b, c, c_other, let, R, M, observe, version)");
    }
    expect("=", "after the statement's name");
    s.expr = expr(0);
    ast_.statements.push_back(s);
  }

  // key NAME : TYPE = VALUE [in [MIN, MAX]] [choices "a|b"] [unit "..."] [help "..."]
  void key(Pos pos) {
    KeyDecl k;
    k.pos = peek().pos;
    k.name = name("the key's name");
    expect(":", "after the key's name (key NAME : number = ...)");
    const Pos type_at = peek().pos;
    k.type = name("the key's type");
    if (k.type != "number" && k.type != "integer" && k.type != "boolean" && k.type != "string") {
      fail(type_at, "unknown key type '" + k.type + "' (number, integer, boolean or string)");
    }
    expect("=", "before the key's default");
    if (k.type == "string") {
      if (peek().kind != Tok::String) fail(peek().pos, "a string key's default is a string");
      k.default_string = t_[at_++].text;
    } else if (k.type == "boolean") {
      if (is_word("true") || is_word("false")) {
        k.default_number = peek().text == "true" ? 1.0 : 0.0;
        ++at_;
      } else {
        fail(peek().pos, "a boolean key's default is true or false");
      }
    } else {
      k.default_number = signed_number();
    }
    while (peek().kind == Tok::Name) {
      const Token& attr = t_[at_++];
      if (attr.text == "in") {
        expect("[", "to open the range: in [MIN, MAX]");
        k.min = signed_number();
        expect(",", "between the range's ends");
        k.max = signed_number();
        expect("]", "to close the range");
        k.has_range = true;
      } else if (attr.text == "unit" || attr.text == "help" || attr.text == "choices") {
        if (peek().kind != Tok::String) fail(peek().pos, "expected a string after '" + attr.text + "'");
        std::string& field = attr.text == "unit" ? k.unit : attr.text == "help" ? k.help : k.choices;
        field = t_[at_++].text;
      } else {
        fail(attr.pos, "unknown key attribute '" + attr.text + "' (in, unit, help, choices)");
      }
    }
    (void)pos;
    ast_.keys.push_back(k);
  }

  double signed_number() {
    bool negative = false;
    if (is("-")) {
      negative = true;
      ++at_;
    }
    if (peek().kind != Tok::Number) fail(peek().pos, "expected a number, found " + describe(peek()));
    const double x = t_[at_++].number;
    return negative ? -x : x;
  }

  int add(AstNode n) {
    if (ast_.nodes.size() >= limits_.max_nodes) {
      diag_.error(n.pos, "the file has more than " + std::to_string(limits_.max_nodes) + " expression nodes");
      aborted_ = true;
      throw Abandon{};
    }
    // The tree's height, which a chain a + b + c + ... grows without nesting:
    // bounded too, since compiling and evaluating walk it recursively.
    int height = 1;
    for (int kid : n.kids) height = std::max(height, 1 + heights_[static_cast<std::size_t>(kid)]);
    if (height > limits_.max_height) {
      fail(n.pos, "an expression more than " + std::to_string(limits_.max_height) +
                      " operations deep (a chain that long: name parts of it with let)");
    }
    heights_.push_back(height);
    ast_.nodes.push_back(std::move(n));
    return static_cast<int>(ast_.nodes.size()) - 1;
  }

  struct Depth {
    Parser& p;
    Depth(Parser& parser, Pos at) : p(parser) {
      if (++p.depth_ > p.limits_.max_depth) {
        --p.depth_;
        p.fail(at, "nesting deeper than " + std::to_string(p.limits_.max_depth) + " levels");
      }
    }
    ~Depth() { --p.depth_; }
  };

  // no_gt: inside <...>, where '>' closes the bracket instead of comparing.
  int expr(int no_gt) {
    Depth guard(*this, peek().pos);
    const int c = disjunction(no_gt);
    if (!is("?")) return c;
    AstNode n;
    n.kind = AstKind::Cond;
    n.pos = peek().pos;
    ++at_;
    const int a = expr(no_gt);
    expect(":", "between the two values of a ? b : c");
    const int b = expr(no_gt);
    n.kids = {c, a, b};
    return add(n);
  }
  int logical(int no_gt, const char* word, char op, int (Parser::*next)(int)) {
    int left = (this->*next)(no_gt);
    while (is_word(word)) {
      AstNode n;
      n.kind = AstKind::Binary;
      n.pos = peek().pos;
      n.op = op;
      n.text = word;
      ++at_;
      const int right = (this->*next)(no_gt);
      n.kids = {left, right};
      left = add(n);
    }
    return left;
  }
  int disjunction(int no_gt) { return logical(no_gt, "or", '|', &Parser::conjunction); }
  int conjunction(int no_gt) { return logical(no_gt, "and", '&', &Parser::negation); }
  int negation(int no_gt) {
    if (is_word("not")) {
      Depth guard(*this, peek().pos);
      AstNode n;
      n.kind = AstKind::Not;
      n.pos = peek().pos;
      ++at_;
      n.kids = {negation(no_gt)};
      return add(n);
    }
    return comparison(no_gt);
  }
  bool comparison_ahead(int no_gt) const {
    if (peek().kind != Tok::Punct) return false;
    const std::string& s = peek().text;
    return s == "<" || s == "<=" || s == ">=" || s == "=" || s == "==" || s == "!=" || (s == ">" && !no_gt);
  }
  int comparison(int no_gt) {
    const int first = additive(no_gt);
    if (!comparison_ahead(no_gt)) return first;
    AstNode n;
    n.kind = AstKind::Compare;
    n.pos = ast_.nodes[static_cast<std::size_t>(first)].pos;
    n.kids = {first};
    while (comparison_ahead(no_gt)) {
      std::string op = t_[at_++].text;
      if (op == "==") op = "=";
      n.ops.push_back(op);
      n.kids.push_back(additive(no_gt));
    }
    return add(n);
  }
  int additive(int no_gt) {
    int left = multiplicative(no_gt);
    while (is("+") || is("-")) {
      AstNode n;
      n.kind = AstKind::Binary;
      n.pos = peek().pos;
      n.op = t_[at_++].text[0];
      n.kids = {left, multiplicative(no_gt)};
      left = add(n);
    }
    return left;
  }
  int multiplicative(int no_gt) {
    int left = unary(no_gt);
    while (is("*") || is("/")) {
      AstNode n;
      n.kind = AstKind::Binary;
      n.pos = peek().pos;
      n.op = t_[at_++].text[0];
      n.kids = {left, unary(no_gt)};
      left = add(n);
    }
    return left;
  }
  int unary(int no_gt) {
    if (is("-")) {
      Depth guard(*this, peek().pos);
      AstNode n;
      n.kind = AstKind::Neg;
      n.pos = peek().pos;
      ++at_;
      n.kids = {unary(no_gt)};
      return add(n);
    }
    return postfix(no_gt);
  }
  int postfix(int no_gt) {
    int base = primary(no_gt);
    while (is(".")) {
      AstNode n;
      n.kind = AstKind::Component;
      n.pos = peek().pos;
      ++at_;
      const Pos at = peek().pos;
      const std::string axis = name("x, y or z after '.'");
      if (axis != "x" && axis != "y" && axis != "z") fail(at, "a component is .x, .y or .z, not ." + axis);
      n.number = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      n.kids = {base};
      base = add(n);
    }
    return base;
  }
  int primary(int no_gt) {
    Depth guard(*this, peek().pos);
    const Token& t = peek();
    AstNode n;
    n.pos = t.pos;
    if (t.kind == Tok::Number) {
      n.kind = AstKind::Number;
      n.number = t.number;
      ++at_;
      return add(n);
    }
    if (t.kind == Tok::String) {
      n.kind = AstKind::String;
      n.text = t.text;
      ++at_;
      return add(n);
    }
    if (t.kind == Tok::Name) {
      n.text = t.text;
      ++at_;
      if (!is("(")) {
        n.kind = AstKind::Name;
        return add(n);
      }
      const Pos open_at = peek().pos;
      ++at_;
      if (kReducers.count(n.text) && peek().kind == Tok::Name && is("=", 1)) {
        n.kind = AstKind::Reduce;
        n.var = t_[at_].text;
        at_ += 2;
        const int lo = expr(0);
        expect("..", "between the range's ends: k = FIRST..LAST");
        const int hi = expr(0);
        expect(",", "between the range and the value");
        const int body = expr(0);
        close(")", open_at, "to close the call");
        n.kids = {lo, hi, body};
        return add(n);
      }
      n.kind = AstKind::Call;
      if (!is(")")) {
        n.kids.push_back(expr(0));
        while (is(",")) {
          ++at_;
          n.kids.push_back(expr(0));
        }
      }
      close(")", open_at, "to close the call");
      return add(n);
    }
    if (t.kind == Tok::Punct && t.text == "(") {
      ++at_;
      const int first = expr(0);
      if (is(",")) {
        n.kind = AstKind::Vector;
        n.kids = {first};
        while (is(",")) {
          ++at_;
          n.kids.push_back(expr(0));
        }
        close(")", t.pos, "to close the vector");
        if (n.kids.size() != 3) fail(n.pos, "a vector has 3 components, this one " + std::to_string(n.kids.size()));
        return add(n);
      }
      close(")", t.pos, "to close the bracket");
      return first;
    }
    if (t.kind == Tok::Punct && t.text == "<") {
      ++at_;
      n.kind = AstKind::Bracket;
      n.kids = {expr(1)};
      close(">", t.pos, "to close the condition <...>");
      return add(n);
    }
    if (t.kind == Tok::Punct && t.text == "|") {
      ++at_;
      n.kind = AstKind::Abs;
      n.kids = {expr(0)};
      close("|", t.pos, "to close |...|");
      return add(n);
    }
    (void)no_gt;
    fail(t.pos, "expected a value, found " + describe(t));
  }

  std::vector<Token> t_;
  std::size_t at_ = 0;
  Diagnostics& diag_;
  ParseLimits limits_;
  Ast ast_;
  std::vector<int> heights_;  // per node
  int depth_ = 0;
  bool aborted_ = false;
};

}  // namespace

Ast parse_formula(const std::string& text, Diagnostics& diag, const ParseLimits& limits) {
  if (text.size() > limits.max_bytes) {
    diag.error({1, 1}, "the formula file has " + std::to_string(text.size()) + " bytes; the limit is " +
                           std::to_string(limits.max_bytes));
    return {};
  }
  Lexer lexer(text, diag);
  std::vector<Token> tokens = lexer.run(limits.max_nodes * 2);
  if (!diag.empty()) return {};  // a bad character: the tokens around it mean little
  return Parser(std::move(tokens), diag, limits).run();
}

}  // namespace sixmat::formula
