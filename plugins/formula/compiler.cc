#include "compiler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "evaluator.h"

namespace sixmat::formula {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRefused = -2;  // a rule's node when the rule was refused (the Program is never used then)

// What an expression reads, as bits.
enum Uses : unsigned { kUsesI = 1, kUsesJ = 2, kUsesState = 4, kUsesP0 = 8, kUsesTerrain = 16, kUsesVar = 32 };

enum class Type { Number, Vector, Condition, Text, Bad };

const char* type_name(Type t) {
  switch (t) {
    case Type::Number: return "a number";
    case Type::Vector: return "a vector";
    case Type::Condition: return "a condition";
    case Type::Text: return "a text";
    case Type::Bad: return "an invalid value";
  }
  return "?";
}

struct Info {
  int node = -1;
  Type type = Type::Bad;
  unsigned uses = 0;
  double lo = -kInf, hi = kInf;  // bounds of a number (conditions: 0..1)
};

struct Context {
  const char* what = "";  // the statement, for messages
  unsigned allowed = 0;
  double i_lo = 0, i_hi = 0;
  int road = -1;  // b and c: the value road(j) takes here (0: own particle, 1: road particle)
  struct Bound {
    std::string name;
    int slot;
    double lo, hi;
  };
  std::vector<Bound> vars;
};

const std::set<std::string> kBuiltinNames = {
    "i", "j", "k_", "pi", "count", "true", "false", "p", "v", "m", "p0", "road", "sqrt", "sin", "cos", "tan",
    "exp", "log", "abs", "floor", "mod", "min", "max", "atan2", "pow", "length", "norm", "dot", "cross", "sum",
    "argmin", "argmax", "nearest_road", "road_within", "road_beam", "and", "or", "not"};
const std::set<std::string> kWorldKeys = {"name", "plugin", "position", "yaw", "replicate",
                                          "velocity", "state", "jitter", "file"};

class Compiler {
 public:
  Compiler(const Ast& ast, const KeyValues& keys, Diagnostics& diag, Program& prog)
      : ast_(ast), keys_(keys), diag_(diag), prog_(prog), eval_(prog) {}

  bool run() {
    for (const KeyDecl& k : ast_.keys) key_decl_[k.name] = &k;
    index_statements();
    if (!diag_.empty()) return false;
    if (!read_count()) return false;
    read_parts();
    prog_.p0 = rules("p0", Type::Vector, kUsesI);
    prog_.m0 = rules("m0", Type::Vector, kUsesI);
    prog_.d = rules("d", Type::Number, kUsesI);
    prog_.memory_is_position = rules("memory_is_position", Type::Condition, kUsesI);
    prog_.b = rules("b", Type::Condition, kUsesI | kUsesJ | kUsesP0, 0);
    prog_.c_own = rules("c", Type::Condition, kUsesI | kUsesJ | kUsesP0, 0);
    prog_.c_road = rules("c", Type::Condition, kUsesI | kUsesJ | kUsesP0, 1);
    prog_.c_other = rules("c_other", Type::Condition, kUsesI);
    prog_.R = rules("R", Type::Vector, kUsesI | kUsesState | kUsesP0 | kUsesTerrain);
    prog_.M = rules("M", Type::Vector, kUsesI | kUsesState | kUsesP0 | kUsesTerrain);
    require_everywhere("p0", prog_.p0);
    require_everywhere("d", prog_.d);
    read_observables();
    find_bond_reach();
    prog_.let_count = static_cast<int>(let_slots_);
    prog_.var_count = var_slots_;
    return diag_.empty();
  }

 private:
  struct Let {
    const Statement* s = nullptr;
    int state = 0;  // 0 not compiled, 1 compiling, 2 done
    Info info;
    int slot = -1;
  };

  void index_statements() {
    std::map<std::string, Pos> names;
    auto claim = [&](const std::string& name, Pos at, const char* what) {
      if (kBuiltinNames.count(name)) {
        diag_.error(at, std::string(what) + " '" + name + "' has the name of a built-in");
        return;
      }
      if (auto it = names.find(name); it != names.end()) {
        diag_.error(at, "'" + name + "' is defined twice (first at line " + std::to_string(it->second.line) + ")");
        return;
      }
      names.emplace(name, at);
    };
    for (const KeyDecl& k : ast_.keys) claim(k.name, k.pos, "key");
    for (const Statement& s : ast_.statements) {
      if (s.what == "part") {
        claim(s.name, s.part_pos, "part");
        part_statement_[s.name] = &s;
      } else if (s.what == "let") {
        claim(s.name, s.part_pos, "let");
        lets_[s.name].s = &s;
      } else if (s.what == "count") {
        if (count_) diag_.error(s.pos, "count is given twice");
        count_ = &s;
      }
    }
    if (!count_) diag_.error({1, 1}, "the file has no 'count = ...' (the number of particles)");
  }

  bool read_count() {
    Context ctx;
    ctx.what = "count";
    const Info n = expr(count_->expr, ctx);
    if (n.type == Type::Bad) return false;
    if (n.type != Type::Number || node(n.node).op != Op::Const) {
      diag_.error(pos(count_->expr), "count must be a number made of constants and keys");
      return false;
    }
    const double c = node(n.node).k[0];
    if (!(c >= 1 && c <= kMaxFormulaParticles) || c != std::floor(c)) {
      diag_.error(pos(count_->expr), "count is " + shown(c) + "; it must be a whole number from 1 to " +
                                         std::to_string(kMaxFormulaParticles));
      return false;
    }
    prog_.count = static_cast<int>(c);
    return true;
  }

  void read_parts() {
    for (const Statement& s : ast_.statements) {
      if (s.what != "part") continue;
      Context ctx = init_context("part");
      const Info pred = expr(s.expr, ctx);
      std::vector<std::uint8_t> members(static_cast<std::size_t>(prog_.count), 0);
      if (want(pred, Type::Condition, s.expr)) {
        Frame f(prog_);
        f.let_stamp.assign(let_slots_, 0);
        f.lets.assign(let_slots_, Value{});
        f.vars.assign(static_cast<std::size_t>(var_slots_) + 1, 0.0);
        f.new_call();
        for (int i = 0; i < prog_.count; ++i) {
          f.i = i;
          f.new_particle();
          members[static_cast<std::size_t>(i)] = eval_.number(pred.node, f) != 0.0;
        }
      }
      part_index_[s.name] = static_cast<int>(prog_.part_names.size());
      prog_.part_names.push_back(s.name);
      prog_.part_members.push_back(std::move(members));
    }
  }

  Context init_context(const char* what) const {
    Context ctx;
    ctx.what = what;
    ctx.allowed = kUsesI;
    ctx.i_lo = 0;
    ctx.i_hi = prog_.count - 1;
    return ctx;
  }

  // The rules of one kind: which node each particle uses (-1: none).
  std::vector<int> rules(const char* what, Type type, unsigned allowed, int road = -1) {
    std::vector<int> out(static_cast<std::size_t>(prog_.count), -1);
    std::vector<int> line_of(out.size(), 0);
    for (const Statement& s : ast_.statements) {
      if (s.what != what) continue;
      const std::vector<std::uint8_t>* members = nullptr;
      if (!s.part.empty()) {
        auto it = part_index_.find(s.part);
        if (it == part_index_.end()) {
          diag_.error(s.part_pos, "unknown part '" + s.part + "'" + known_parts());
          continue;
        }
        members = &prog_.part_members[static_cast<std::size_t>(it->second)];
      }
      Context ctx;
      ctx.what = what;
      ctx.allowed = allowed;
      ctx.road = road;
      ctx.i_lo = kInf;
      ctx.i_hi = -kInf;
      for (int i = 0; i < prog_.count; ++i) {
        if (members && !(*members)[static_cast<std::size_t>(i)]) continue;
        ctx.i_lo = std::min<double>(ctx.i_lo, i);
        ctx.i_hi = std::max<double>(ctx.i_hi, i);
      }
      if (ctx.i_lo > ctx.i_hi) continue;  // an empty part: its rule applies nowhere
      Info e = expr(s.expr, ctx);
      if (type == Type::Condition && e.type == Type::Number) e.type = Type::Condition;  // nonzero holds
      bool ok = want(e, type, s.expr);
      if (ok && road == 1 && (e.uses & ~kUsesI)) {
        diag_.error(start(s.expr), "for a road particle j, c may read i and the keys only (road(j) = 1 here): "
                                 "it cannot read j, p0 or the state");
        ok = false;
      }
      // A refused rule still covers its particles: one error, not one per particle.
      if (!ok) e.node = kRefused;
      for (int i = 0; i < prog_.count; ++i) {
        if (members && !(*members)[static_cast<std::size_t>(i)]) continue;
        auto& slot = out[static_cast<std::size_t>(i)];
        if (slot >= 0 || slot == kRefused) {
          diag_.error(s.pos, std::string("particle ") + std::to_string(i) + " has two " + what +
                                 " rules (the other at line " + std::to_string(line_of[static_cast<std::size_t>(i)]) + ")");
          break;
        }
        slot = e.node;
        line_of[static_cast<std::size_t>(i)] = s.pos.line;
      }
    }
    return out;
  }

  void require_everywhere(const char* what, const std::vector<int>& rule) {
    for (std::size_t i = 0; i < rule.size(); ++i) {
      if (rule[i] >= 0 || rule[i] == kRefused) continue;
      diag_.error({1, 1}, std::string("particle ") + std::to_string(i) + " has no " + what + " rule (write '" +
                              what + " = ...' or '" + what + " PART = ...' for a part holding it)");
      return;
    }
  }

  void read_observables() {
    std::set<std::string> seen;
    for (const Statement& s : ast_.statements) {
      if (s.what != "observe") continue;
      if (!seen.insert(s.name).second) {
        diag_.error(s.part_pos, "observable '" + s.name + "' is defined twice");
        continue;
      }
      Context ctx;
      ctx.what = "observe";
      ctx.allowed = kUsesState | kUsesP0 | kUsesTerrain;
      Info e = expr(s.expr, ctx);
      if (e.type == Type::Condition) e.type = Type::Number;
      if (!want(e, Type::Number, s.expr)) continue;
      prog_.observable_names.push_back(s.name);
      prog_.observables.push_back(e.node);
    }
  }

  // b holds only below some distance |p0_j - p0_i| < H in every rule: bonds
  // are then listed on a grid of cells H wide.
  void find_bond_reach() {
    double reach = 0.0;
    for (int node_id : prog_.b) {
      if (node_id < 0) continue;
      const double h = reach_of(node_id);
      if (!(h < kInf)) {
        prog_.bond_reach = 0.0;
        return;
      }
      reach = std::max(reach, h);
    }
    prog_.bond_reach = reach;
  }
  bool is_index(int id, Op op) const { return node(id).op == op; }
  bool is_rest_distance(int id) const {
    const Node& n = node(id);
    if (n.op != Op::Length) return false;
    const Node& d = node(n.a);
    if (d.op != Op::Sub || node(d.a).op != Op::P0 || node(d.b).op != Op::P0) return false;
    const bool ji = is_index(node(d.a).a, Op::J) && is_index(node(d.b).a, Op::I);
    const bool ij = is_index(node(d.a).a, Op::I) && is_index(node(d.b).a, Op::J);
    return ji || ij;
  }
  double reach_of(int id) const {
    const Node& n = node(id);
    switch (n.op) {
      case Op::Const: return n.k[0] == 0.0 ? 0.0 : kInf;
      case Op::Select:
        if (node(n.c).op == Op::Const && node(n.c).k[0] == 0.0) return reach_of(n.a);
        return std::max(reach_of(n.b), reach_of(n.c));
      case Op::And: return std::min(reach_of(n.a), reach_of(n.b));
      case Op::Lt:
      case Op::Le:
        if (is_rest_distance(n.a) && node(n.b).op == Op::Const) return std::max(0.0, node(n.b).k[0]);
        return kInf;
      case Op::Gt:
      case Op::Ge:
        if (is_rest_distance(n.b) && node(n.a).op == Op::Const) return std::max(0.0, node(n.a).k[0]);
        return kInf;
      case Op::Add:
        if (node(n.a).op == Op::Const && node(n.a).k[0] == 0.0) return reach_of(n.b);
        return kInf;
      default: return kInf;
    }
  }

  // ---- expressions ------------------------------------------------------

  const AstNode& ast(int id) const { return ast_.nodes[static_cast<std::size_t>(id)]; }
  Pos pos(int id) const { return ast(id).pos; }
  // Where the expression starts: its leftmost operand (pos() of an operator
  // node is the operator).
  Pos start(int id) const {
    for (int depth = 0; depth < 10000; ++depth) {
      const AstNode& a = ast(id);
      if (a.kind != AstKind::Binary && a.kind != AstKind::Compare && a.kind != AstKind::Cond &&
          a.kind != AstKind::Component) {
        return a.pos;
      }
      id = a.kids[0];
    }
    return ast(id).pos;
  }
  const Node& node(int id) const { return prog_.nodes[static_cast<std::size_t>(id)]; }

  static std::string shown(double x) {
    if (x == kInf) return "inf";
    if (x == -kInf) return "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
  }
  std::string known_parts() const {
    if (prog_.part_names.empty()) return " (the file declares no parts)";
    std::string s = " (parts:";
    for (const std::string& p : prog_.part_names) s += " " + p;
    return s + ")";
  }

  bool want(const Info& e, Type type, int at) {
    if (e.type == Type::Bad) return false;
    if (e.type == type) return true;
    std::string hint;
    if (type == Type::Number && e.type == Type::Condition) hint = " (write <...> for 1 where it holds, 0 elsewhere)";
    if (type == Type::Condition && e.type == Type::Number) hint = " (compare it: x != 0)";
    if (type == Type::Number && e.type == Type::Vector) hint = " (take a component, .x, or |...|)";
    diag_.error(start(at), std::string("type mismatch: ") + type_name(type) + " is wanted here, this is " +
                             type_name(e.type) + hint);
    return false;
  }

  Info bad() { return Info{}; }

  // Appends a node; folds it to a constant when it reads nothing.
  Info make(Node n, Type type, unsigned uses, double lo, double hi, bool foldable = true) {
    const int id = static_cast<int>(prog_.nodes.size());
    prog_.nodes.push_back(n);
    Info info{id, type, uses, lo, hi};
    if (type == Type::Condition) {
      info.lo = std::max(0.0, lo);
      info.hi = std::min(1.0, hi);
    }
    if (n.op == Op::Const) return info;
    if (!foldable) return hoisted(info);
    for (int kid : {n.a, n.b, n.c}) {
      if (kid >= 0 && node(kid).op != Op::Const) return hoisted(info);
    }
    Frame f(prog_);
    const Value v = eval_.eval(id, f);
    prog_.nodes.resize(static_cast<std::size_t>(id));
    return constant(v, type);
  }
  // A value the same for every particle of a call (it reads the state or
  // the road, never i, j or a bound index) is computed once per call: the
  // model's text writes p_53 - p_61 in every R_i, the Roller's beams in each
  // wheel particle's. The same operations in the same order: the same bits.
  Info hoisted(Info info) {
    const Node& n = node(info.node);
    const bool cheap = n.op == Op::Let || n.op == Op::P || n.op == Op::V || n.op == Op::M ||
                       n.op == Op::P0 || n.op == Op::Comp || n.op == Op::Var;
    const bool uniform = !(info.uses & (kUsesI | kUsesJ | kUsesVar));
    const bool reads = info.uses & (kUsesState | kUsesTerrain | kUsesP0);
    if (cheap || !uniform || !reads) return info;
    Node l;
    l.op = Op::Let;
    l.vec = n.vec;
    l.a = static_cast<int>(let_slots_++);
    l.b = info.node;
    l.c = 0;
    info.node = static_cast<int>(prog_.nodes.size());
    prog_.nodes.push_back(l);
    return info;
  }
  Info constant(Value v, Type type) {
    Node n;
    n.op = Op::Const;
    n.vec = type == Type::Vector;
    n.k = {v.x, v.y, v.z};
    const int id = static_cast<int>(prog_.nodes.size());
    prog_.nodes.push_back(n);
    const bool number = type != Type::Vector;
    return {id, type, 0, number ? v.x : -kInf, number ? v.x : kInf};
  }
  Info number(double x) { return constant({x, 0, 0}, Type::Number); }

  Info expr(int id, Context& ctx) {
    const AstNode& a = ast(id);
    switch (a.kind) {
      case AstKind::Number: return number(a.number);
      case AstKind::String: {
        Info t = constant({}, Type::Text);
        texts_[t.node] = a.text;
        return t;
      }
      case AstKind::Name: return name(id, ctx);
      case AstKind::Call: return call(id, ctx);
      case AstKind::Vector: {
        Info x[3];
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
          x[k] = expr(a.kids[static_cast<std::size_t>(k)], ctx);
          ok = want(x[k], Type::Number, a.kids[static_cast<std::size_t>(k)]) && ok;
        }
        if (!ok) return bad();
        Node n;
        n.op = Op::MakeVec;
        n.vec = true;
        n.a = x[0].node;
        n.b = x[1].node;
        n.c = x[2].node;
        return make(n, Type::Vector, x[0].uses | x[1].uses | x[2].uses, -kInf, kInf);
      }
      case AstKind::Neg: {
        const Info x = expr(a.kids[0], ctx);
        if (x.type == Type::Bad) return bad();
        if (x.type != Type::Number && x.type != Type::Vector) return want(x, Type::Number, a.kids[0]), bad();
        Node n;
        n.op = Op::Neg;
        n.vec = x.type == Type::Vector;
        n.a = x.node;
        return make(n, x.type, x.uses, -x.hi, -x.lo);
      }
      case AstKind::Not: {
        const Info x = expr(a.kids[0], ctx);
        if (!want(x, Type::Condition, a.kids[0])) return bad();
        Node n;
        n.op = Op::Not;
        n.a = x.node;
        return make(n, Type::Condition, x.uses, 0, 1);
      }
      case AstKind::Binary:
        if (a.op == '&' || a.op == '|') return logical(id, ctx);
        if (a.op == '*') return product(id, ctx);
        return arithmetic(id, ctx);
      case AstKind::Compare: return compare(id, ctx);
      case AstKind::Cond: {
        const Info c = expr(a.kids[0], ctx);
        const Info x = expr(a.kids[1], ctx);
        const Info y = expr(a.kids[2], ctx);
        const bool ok = want(c, Type::Condition, a.kids[0]);
        if (!ok || x.type == Type::Bad || y.type == Type::Bad) return bad();
        return select(c, x, y, a.kids[2]);
      }
      case AstKind::Bracket: {
        const Info c = expr(a.kids[0], ctx);
        if (!want(c, Type::Condition, a.kids[0])) return bad();
        return select(c, number(1.0), number(0.0), id);
      }
      case AstKind::Abs: {
        const Info x = expr(a.kids[0], ctx);
        if (x.type == Type::Bad) return bad();
        Node n;
        n.a = x.node;
        if (x.type == Type::Vector) {
          n.op = Op::Length;
          return make(n, Type::Number, x.uses, 0, kInf);
        }
        if (!want(x, Type::Number, a.kids[0])) return bad();
        n.op = Op::Abs;
        const double m = std::max(std::fabs(x.lo), std::fabs(x.hi));
        const double lo = x.lo <= 0 && 0 <= x.hi ? 0 : std::min(std::fabs(x.lo), std::fabs(x.hi));
        return make(n, Type::Number, x.uses, lo, m);
      }
      case AstKind::Component: {
        const Info x = expr(a.kids[0], ctx);
        if (!want(x, Type::Vector, a.kids[0])) return bad();
        Node n;
        n.op = Op::Comp;
        n.a = x.node;
        n.c = static_cast<int>(a.number);
        return make(n, Type::Number, x.uses, -kInf, kInf);
      }
      case AstKind::Reduce: return reduce(id, ctx);
    }
    return bad();
  }

  Info select(const Info& c, Info x, Info y, int at) {
    if (x.type == Type::Condition && y.type == Type::Condition) {
      // a condition either way
    } else {
      if (x.type == Type::Condition) x.type = Type::Number, x.lo = 0, x.hi = 1;
      if (y.type == Type::Condition) y.type = Type::Number, y.lo = 0, y.hi = 1;
    }
    // A 0 where a vector is wanted is the zero vector.
    if (x.type == Type::Vector && y.type == Type::Number && is_zero(y)) y = constant({}, Type::Vector);
    if (y.type == Type::Vector && x.type == Type::Number && is_zero(x)) x = constant({}, Type::Vector);
    if (x.type != y.type || x.type == Type::Text) {
      diag_.error(pos(at), std::string("type mismatch: the two values are ") + type_name(x.type) + " and " +
                               type_name(y.type));
      return bad();
    }
    if (node(c.node).op == Op::Const) return node(c.node).k[0] != 0.0 ? x : y;
    if (node(x.node).op == Op::Const && node(y.node).op == Op::Const && node(x.node).k == node(y.node).k &&
        std::signbit(node(x.node).k[0]) == std::signbit(node(y.node).k[0])) {
      return x;
    }
    Node n;
    n.op = Op::Select;
    n.vec = x.type == Type::Vector;
    n.a = c.node;
    n.b = x.node;
    n.c = y.node;
    return make(n, x.type, c.uses | x.uses | y.uses, std::min(x.lo, y.lo), std::max(x.hi, y.hi), false);
  }
  bool is_zero(const Info& x) const {
    const Node& n = node(x.node);
    return n.op == Op::Const && n.k[0] == 0.0 && !n.vec;
  }

  Info logical(int id, Context& ctx) {
    const AstNode& a = ast(id);
    const Info x = expr(a.kids[0], ctx);
    const Info y = expr(a.kids[1], ctx);
    const bool ok = want(x, Type::Condition, a.kids[0]);
    if (!(want(y, Type::Condition, a.kids[1]) && ok)) return bad();
    const bool is_and = a.op == '&';
    if (node(x.node).op == Op::Const) return (node(x.node).k[0] != 0.0) == is_and ? y : x;
    Node n;
    n.op = is_and ? Op::And : Op::Or;
    n.a = x.node;
    n.b = y.node;
    return make(n, Type::Condition, x.uses | y.uses, 0, 1, false);
  }

  Info compare(int id, Context& ctx) {
    const AstNode& a = ast(id);
    std::vector<Info> xs;
    bool ok = true;
    for (int kid : a.kids) {
      xs.push_back(expr(kid, ctx));
      if (xs.back().type == Type::Bad) ok = false;
    }
    if (!ok) return bad();
    Info all{};
    for (std::size_t k = 0; k < a.ops.size(); ++k) {
      const Info& x = xs[k];
      const Info& y = xs[k + 1];
      const std::string& op = a.ops[k];
      Info c;
      if (x.type == Type::Text || y.type == Type::Text) {
        if (x.type != Type::Text || y.type != Type::Text || (op != "=" && op != "!=")) {
          diag_.error(pos(a.kids[k + 1]), "a text can only be compared with a text by = or !=");
          return bad();
        }
        const bool same = texts_[x.node] == texts_[y.node];
        c = constant({(op == "=") == same ? 1.0 : 0.0, 0, 0}, Type::Condition);
      } else {
        if (!want(x, Type::Number, a.kids[k]) || !want(y, Type::Number, a.kids[k + 1])) return bad();
        Node n;
        n.op = op == "<" ? Op::Lt : op == "<=" ? Op::Le : op == ">" ? Op::Gt : op == ">=" ? Op::Ge
                                                                               : op == "=" ? Op::Eq : Op::Ne;
        n.a = x.node;
        n.b = y.node;
        c = make(n, Type::Condition, x.uses | y.uses, 0, 1);
      }
      if (k == 0) {
        all = c;
      } else if (node(all.node).op == Op::Const) {
        if (node(all.node).k[0] != 0.0) all = c;
      } else if (!(node(c.node).op == Op::Const && node(c.node).k[0] != 0.0)) {
        Node n;
        n.op = Op::And;
        n.a = all.node;
        n.b = c.node;
        all = make(n, Type::Condition, all.uses | c.uses, 0, 1, false);
      }
    }
    return all;
  }

  // a * b * <P> * c: where some <P> fails the product is 0, and its other
  // factors are not evaluated (the model's 0 times anything).
  Info product(int id, Context& ctx) {
    std::vector<int> factors;
    int at = id;
    while (ast(at).kind == AstKind::Binary && ast(at).op == '*') {
      factors.push_back(ast(at).kids[1]);
      at = ast(at).kids[0];
    }
    factors.push_back(at);
    std::reverse(factors.begin(), factors.end());
    std::vector<Info> conditions;
    Info prod{};
    bool have = false, ok = true;
    for (int f : factors) {
      if (ast(f).kind == AstKind::Bracket) {
        const Info c = expr(ast(f).kids[0], ctx);
        if (!want(c, Type::Condition, ast(f).kids[0])) ok = false;
        conditions.push_back(c);
        continue;
      }
      const Info x = expr(f, ctx);
      if (x.type == Type::Bad) {
        ok = false;
        continue;
      }
      if (!ok) continue;
      if (!have) {
        if (x.type != Type::Number && x.type != Type::Vector) {
          want(x, Type::Number, f);
          ok = false;
          continue;
        }
        prod = x;
        have = true;
      } else {
        prod = multiply(prod, x, f, ctx);
        if (prod.type == Type::Bad) ok = false;
      }
    }
    if (!ok) return bad();
    if (!have) prod = number(1.0);
    if (conditions.empty()) return prod;
    Info all = conditions[0];
    for (std::size_t k = 1; k < conditions.size(); ++k) {
      if (node(all.node).op == Op::Const) {
        if (node(all.node).k[0] != 0.0) all = conditions[k];
        continue;
      }
      Node n;
      n.op = Op::And;
      n.a = all.node;
      n.b = conditions[k].node;
      all = make(n, Type::Condition, all.uses | conditions[k].uses, 0, 1, false);
    }
    const Info zero = prod.type == Type::Vector ? constant({}, Type::Vector) : number(0.0);
    return select(all, prod, zero, id);
  }

  Info multiply(const Info& x, const Info& y, int at, Context& ctx) {
    Node n;
    n.a = x.node;
    n.b = y.node;
    if (x.type == Type::Number && y.type == Type::Number) {
      // In b and c, a constant 0 factor is 0 whatever the other (road(j) terms).
      if (ctx.road >= 0 && (is_zero(x) || is_zero(y))) return number(0.0);
      n.op = Op::Mul;
      const double c[4] = {x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi};
      double lo = kInf, hi = -kInf;
      for (double v : c) {
        if (std::isnan(v)) v = 0.0;  // 0 * inf: one of the bounds is exactly 0
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      return make(n, Type::Number, x.uses | y.uses, lo, hi);
    }
    if (x.type == Type::Number && y.type == Type::Vector) {
      n.op = Op::MulSV;
      n.vec = true;
      return make(n, Type::Vector, x.uses | y.uses, -kInf, kInf);
    }
    if (x.type == Type::Vector && y.type == Type::Number) {
      n.op = Op::MulVS;
      n.vec = true;
      return make(n, Type::Vector, x.uses | y.uses, -kInf, kInf);
    }
    if (x.type == Type::Vector && y.type == Type::Vector) {
      diag_.error(pos(at), "type mismatch: a vector times a vector (write dot(a, b) or cross(a, b))");
      return bad();
    }
    want(x.type == Type::Condition ? x : y, Type::Number, at);
    return bad();
  }

  Info arithmetic(int id, Context& ctx) {
    const AstNode& a = ast(id);
    const Info x = expr(a.kids[0], ctx);
    const Info y = expr(a.kids[1], ctx);
    if (x.type == Type::Bad || y.type == Type::Bad) return bad();
    for (const Info* e : {&x, &y}) {
      if (e->type == Type::Condition || e->type == Type::Text) {
        return want(*e, Type::Number, e == &x ? a.kids[0] : a.kids[1]), bad();
      }
    }
    Node n;
    n.a = x.node;
    n.b = y.node;
    if (a.op == '/') {
      if (y.type != Type::Number) {
        diag_.error(pos(a.kids[1]), "type mismatch: a division by a vector");
        return bad();
      }
      if (!(y.lo > 0.0 || y.hi < 0.0)) {
        diag_.error(start(a.kids[1]), "a division that can be by zero: the divisor can be anywhere in " +
                                        shown(y.lo) + ".." + shown(y.hi));
        return bad();
      }
      n.op = x.type == Type::Vector ? Op::DivVS : Op::Div;
      n.vec = x.type == Type::Vector;
      const double c[4] = {x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi};
      double lo = kInf, hi = -kInf;
      for (double v : c) {
        if (std::isnan(v)) v = 0.0;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      return make(n, x.type, x.uses | y.uses, lo, hi);
    }
    if (x.type != y.type) {
      diag_.error(pos(id), std::string("type mismatch: ") + type_name(x.type) + " " + a.op + " " + type_name(y.type));
      return bad();
    }
    n.op = a.op == '+' ? Op::Add : Op::Sub;
    n.vec = x.type == Type::Vector;
    const double lo = a.op == '+' ? x.lo + y.lo : x.lo - y.hi;
    const double hi = a.op == '+' ? x.hi + y.hi : x.hi - y.lo;
    return make(n, x.type, x.uses | y.uses, std::isnan(lo) ? -kInf : lo, std::isnan(hi) ? kInf : hi);
  }

  Info name(int id, Context& ctx) {
    const AstNode& a = ast(id);
    const std::string& s = a.text;
    for (auto it = ctx.vars.rbegin(); it != ctx.vars.rend(); ++it) {
      if (it->name != s) continue;
      Node n;
      n.op = Op::Var;
      n.a = it->slot;
      return make(n, Type::Number, kUsesVar, it->lo, it->hi, false);
    }
    if (s == "i" || s == "j") {
      const unsigned bit = s == "i" ? kUsesI : kUsesJ;
      if (!(ctx.allowed & bit)) {
        diag_.error(a.pos, "'" + s + "' has no meaning in " + ctx.what +
                               (s == "j" ? " (j is the partner in b and c)" : " (it holds for the whole entity)"));
        return bad();
      }
      Node n;
      n.op = s == "i" ? Op::I : Op::J;
      const double lo = s == "i" ? ctx.i_lo : 0, hi = s == "i" ? ctx.i_hi : prog_.count - 1;
      return make(n, Type::Number, bit, lo, hi, false);
    }
    if (s == "pi") return number(std::numbers::pi);
    if (s == "true" || s == "false") return constant({s == "true" ? 1.0 : 0.0, 0, 0}, Type::Condition);
    if (s == "count" && prog_.count > 0) return number(prog_.count);
    if (auto k = key_decl_.find(s); k != key_decl_.end()) {
      if (k->second->type == "string") {
        Info t = constant({}, Type::Text);
        auto v = keys_.texts.find(s);
        texts_[t.node] = v != keys_.texts.end() ? v->second : k->second->default_string;
        return t;
      }
      auto v = keys_.numbers.find(s);
      const double x = v != keys_.numbers.end() ? v->second : k->second->default_number;
      return constant({x, 0, 0}, k->second->type == "boolean" ? Type::Condition : Type::Number);
    }
    if (auto l = lets_.find(s); l != lets_.end()) return let(l->second, a.pos, ctx);
    if (part_statement_.count(s)) {
      diag_.error(a.pos, "part '" + s + "' is a condition of an index: write " + s + "(i)");
      return bad();
    }
    if (s == "p" || s == "v" || s == "m" || s == "p0") {
      diag_.error(a.pos, "'" + s + "' needs a particle: " + s + "(i)");
      return bad();
    }
    diag_.error(a.pos, "unknown name '" + s + "'");
    return bad();
  }

  Info let(Let& l, Pos at, Context& ctx) {
    if (l.state == 1) {
      diag_.error(at, "let '" + l.s->name + "' is defined in terms of itself");
      return bad();
    }
    if (l.state == 0) {
      // Lets through lets: bounded, as the tree they make is walked recursively.
      if (let_depth_ >= kMaxLetDepth) {
        diag_.error(at, "let '" + l.s->name + "' is defined through more than " + std::to_string(kMaxLetDepth) +
                            " lets in a row");
        return bad();
      }
      ++let_depth_;
      l.state = 1;
      Context own;
      own.what = "a let";
      own.allowed = kUsesI | kUsesJ | kUsesState | kUsesP0 | kUsesTerrain;
      own.i_lo = 0;
      own.i_hi = prog_.count - 1;
      l.info = expr(l.s->expr, own);
      if (l.info.type == Type::Text) {
        diag_.error(pos(l.s->expr), "a let holds a number, a vector or a condition, not a text");
        l.info = bad();
      }
      l.slot = static_cast<int>(let_slots_++);
      l.state = 2;
      --let_depth_;
    }
    if (l.info.type == Type::Bad) return bad();
    const unsigned extra = l.info.uses & ~ctx.allowed & ~kUsesVar;
    if (extra) {
      diag_.error(at, "let '" + l.s->name + "' reads " + uses_text(extra) + ", which " + ctx.what + " cannot");
      return bad();
    }
    if (node(l.info.node).op == Op::Const) return l.info;
    Node n;
    n.op = Op::Let;
    n.vec = l.info.type == Type::Vector;
    n.a = l.slot;
    n.b = l.info.node;
    n.c = (l.info.uses & (kUsesI | kUsesJ)) ? 1 : 0;
    Info out = l.info;
    const int node_id = static_cast<int>(prog_.nodes.size());
    prog_.nodes.push_back(n);
    out.node = node_id;
    return out;
  }

  static std::string uses_text(unsigned u) {
    std::string s;
    auto add = [&](const char* t) { s += (s.empty() ? "" : " and ") + std::string(t); };
    if (u & kUsesI) add("i");
    if (u & kUsesJ) add("j");
    if (u & kUsesState) add("the state (p, v, m)");
    if (u & kUsesP0) add("p0");
    if (u & kUsesTerrain) add("the road");
    return s;
  }

  bool check_index(const Info& x, int at) {
    if (!want(x, Type::Number, at)) return false;
    if (x.lo >= 0 && x.hi <= prog_.count - 1) return true;
    if (x.lo > -kInf && x.hi < kInf) {
      diag_.error(start(at), "index outside the entity: it can be " + shown(x.lo) + ".." + shown(x.hi) +
                               ", the particles are 0.." + std::to_string(prog_.count - 1));
    } else {
      diag_.error(start(at), "an index that cannot be bounded (it reads the state): the particles are 0.." +
                               std::to_string(prog_.count - 1));
    }
    return false;
  }

  Info call(int id, Context& ctx) {
    const AstNode& a = ast(id);
    const std::string& f = a.text;
    const std::size_t argc = a.kids.size();
    auto arity = [&](std::size_t want_n) {
      if (argc == want_n) return true;
      diag_.error(a.pos, f + "(...) takes " + std::to_string(want_n) + " argument" + (want_n == 1 ? "" : "s") +
                             ", here " + std::to_string(argc));
      return false;
    };
    std::vector<Info> x;
    for (int kid : a.kids) x.push_back(expr(kid, ctx));
    for (const Info& e : x) {
      if (e.type == Type::Bad) return bad();
    }
    auto arg = [&](std::size_t k, Type t) { return want(x[k], t, a.kids[k]); };
    Node n;
    if (f == "p" || f == "v" || f == "m" || f == "p0") {
      if (argc != 1 && argc != 2) {
        diag_.error(a.pos, f + "(...) takes a particle and an optional component 1..3: " + f + "(i) or " + f + "(i, 1)");
        return bad();
      }
      const unsigned bit = f == "p0" ? kUsesP0 : kUsesState;
      if (!(ctx.allowed & bit)) {
        diag_.error(a.pos, f + " cannot be read in " + ctx.what +
                               (bit == kUsesState ? " (it is not a formula of the state)" : ""));
        return bad();
      }
      if (!check_index(x[0], a.kids[0])) return bad();
      n.op = f == "p" ? Op::P : f == "v" ? Op::V : f == "m" ? Op::M : Op::P0;
      n.vec = true;
      n.a = x[0].node;
      Info v = make(n, Type::Vector, x[0].uses | bit, -kInf, kInf, false);
      if (argc == 1) return v;
      if (!arg(1, Type::Number)) return bad();
      const Node& c = node(x[1].node);
      if (c.op != Op::Const || !(c.k[0] == 1 || c.k[0] == 2 || c.k[0] == 3)) {
        diag_.error(pos(a.kids[1]), "a component is 1, 2 or 3 (x, y, z)");
        return bad();
      }
      Node comp;
      comp.op = Op::Comp;
      comp.a = v.node;
      comp.c = static_cast<int>(c.k[0]) - 1;
      return make(comp, Type::Number, v.uses, -kInf, kInf, false);
    }
    if (auto part = part_index_.find(f); part != part_index_.end()) {
      if (!arity(1) || !arg(0, Type::Number)) return bad();
      n.op = Op::PartTest;
      n.a = x[0].node;
      n.c = part->second;
      return make(n, Type::Condition, x[0].uses, 0, 1);
    }
    if (part_statement_.count(f)) {
      diag_.error(a.pos, "part '" + f + "' is used before its definition");
      return bad();
    }
    if (f == "road") {
      if (ctx.road < 0) {
        diag_.error(a.pos, "road(j) belongs in b and c, where j may be a road particle");
        return bad();
      }
      if (!arity(1) || !arg(0, Type::Number)) return bad();
      if (ast(a.kids[0]).kind != AstKind::Name || ast(a.kids[0]).text != "j") {
        diag_.error(pos(a.kids[0]), "road(...) asks about the partner j: write road(j)");
        return bad();
      }
      return number(ctx.road);
    }
    struct Unary {
      const char* name;
      Op op;
    };
    static const Unary kUnary[] = {{"sqrt", Op::Sqrt}, {"sin", Op::Sin},   {"cos", Op::Cos},
                                   {"tan", Op::Tan},   {"exp", Op::Exp},   {"log", Op::Log},
                                   {"abs", Op::Abs},   {"floor", Op::Floor}};
    for (const Unary& u : kUnary) {
      if (f != u.name) continue;
      if (!arity(1) || !arg(0, Type::Number)) return bad();
      n.op = u.op;
      n.a = x[0].node;
      double lo = -kInf, hi = kInf;
      if (u.op == Op::Floor) lo = std::floor(x[0].lo), hi = std::floor(x[0].hi);
      if (u.op == Op::Sin || u.op == Op::Cos) lo = -1, hi = 1;
      if (u.op == Op::Abs || u.op == Op::Sqrt || u.op == Op::Exp) lo = 0;
      return make(n, Type::Number, x[0].uses, lo, hi);
    }
    if (f == "min" || f == "max" || f == "mod" || f == "atan2" || f == "pow") {
      if (!arity(2) || !arg(0, Type::Number) || !arg(1, Type::Number)) return bad();
      n.a = x[0].node;
      n.b = x[1].node;
      double lo = -kInf, hi = kInf;
      if (f == "min") n.op = Op::Min2, lo = std::min(x[0].lo, x[1].lo), hi = std::min(x[0].hi, x[1].hi);
      if (f == "max") n.op = Op::Max2, lo = std::max(x[0].lo, x[1].lo), hi = std::max(x[0].hi, x[1].hi);
      if (f == "atan2") n.op = Op::Atan2, lo = -std::numbers::pi, hi = std::numbers::pi;
      if (f == "pow") n.op = Op::Pow;
      if (f == "mod") {
        n.op = Op::Mod;
        if (!(x[1].lo > 0.0)) {
          diag_.error(pos(a.kids[1]), "mod(a, b) needs b > 0: here b can be " + shown(x[1].lo) + ".." + shown(x[1].hi));
          return bad();
        }
        lo = 0, hi = x[1].hi;
      }
      return make(n, Type::Number, x[0].uses | x[1].uses, lo, hi);
    }
    if (f == "length" || f == "norm") {
      if (!arity(1) || !arg(0, Type::Vector)) return bad();
      n.op = f == "length" ? Op::Length : Op::Norm;
      n.vec = f == "norm";
      n.a = x[0].node;
      return make(n, f == "norm" ? Type::Vector : Type::Number, x[0].uses, f == "norm" ? -1 : 0, kInf);
    }
    if (f == "dot" || f == "cross") {
      if (!arity(2) || !arg(0, Type::Vector) || !arg(1, Type::Vector)) return bad();
      n.op = f == "dot" ? Op::Dot : Op::Cross;
      n.vec = f == "cross";
      n.a = x[0].node;
      n.b = x[1].node;
      return make(n, f == "dot" ? Type::Number : Type::Vector, x[0].uses | x[1].uses, -kInf, kInf);
    }
    if (f == "nearest_road" || f == "road_within" || f == "road_beam") {
      if (!(ctx.allowed & kUsesTerrain)) {
        diag_.error(a.pos, f + " asks the road, which " + std::string(ctx.what) + " cannot");
        return bad();
      }
      if (f == "nearest_road") {
        if (!arity(1) || !arg(0, Type::Vector)) return bad();
        n.op = Op::NearestRoad;
        n.vec = true;
        n.a = x[0].node;
        return make(n, Type::Vector, x[0].uses | kUsesTerrain, -kInf, kInf, false);
      }
      if (f == "road_within") {
        if (!arity(2) || !arg(0, Type::Vector) || !arg(1, Type::Number)) return bad();
        n.op = Op::RoadWithin;
        n.a = x[0].node;
        n.b = x[1].node;
        return make(n, Type::Condition, x[0].uses | x[1].uses | kUsesTerrain, 0, 1, false);
      }
      if (!arity(3) || !arg(0, Type::Vector) || !arg(1, Type::Vector) || !arg(2, Type::Number)) return bad();
      n.op = Op::RoadBeam;
      n.a = x[0].node;
      n.b = x[1].node;
      n.c = x[2].node;
      return make(n, Type::Condition, x[0].uses | x[1].uses | x[2].uses | kUsesTerrain, 0, 1, false);
    }
    if (f == "sum" || f == "argmin" || f == "argmax") {
      diag_.error(a.pos, f + " runs over a range: " + f + "(k = FIRST..LAST, value)");
      return bad();
    }
    diag_.error(a.pos, "unknown function '" + f + "'");
    return bad();
  }

  Info reduce(int id, Context& ctx) {
    const AstNode& a = ast(id);
    const Info lo = expr(a.kids[0], ctx);
    const Info hi = expr(a.kids[1], ctx);
    if (!want(lo, Type::Number, a.kids[0]) || !want(hi, Type::Number, a.kids[1])) return bad();
    if (!(lo.lo > -kInf && hi.hi < kInf) || (hi.hi - lo.lo) > 1e7) {
      diag_.error(pos(a.kids[0]), "the range of " + a.text + " must be bounded (at most 10^7 values)");
      return bad();
    }
    if (kBuiltinNames.count(a.var) || key_decl_.count(a.var) || lets_.count(a.var) || part_statement_.count(a.var)) {
      diag_.error(a.pos, "the index '" + a.var + "' hides a name already defined; choose another");
      return bad();
    }
    const int slot = var_slots_++;
    ctx.vars.push_back({a.var, slot, std::ceil(lo.lo), std::floor(hi.hi)});
    Info body = expr(a.kids[2], ctx);
    ctx.vars.pop_back();
    if (body.type == Type::Bad) return bad();
    // The reduction binds its index; inside another one it may still read
    // the outer index (kept as reading one, so never computed once per call).
    if (ctx.vars.empty()) body.uses &= ~kUsesVar;
    Node n;
    n.a = lo.node;
    n.b = hi.node;
    n.d = slot;
    if (a.text == "sum") {
      if (body.type == Type::Condition) body.type = Type::Number;
      if (body.type != Type::Number && body.type != Type::Vector) return want(body, Type::Number, a.kids[2]), bad();
      n.op = Op::Sum;
      n.vec = body.type == Type::Vector;
      n.c = body.node;
      return make(n, body.type, lo.uses | hi.uses | body.uses, -kInf, kInf, false);
    }
    if (!want(body, Type::Number, a.kids[2])) return bad();
    n.c = body.node;
    if (a.text == "min" || a.text == "max") {
      n.op = a.text == "min" ? Op::MinOver : Op::MaxOver;
      return make(n, Type::Number, lo.uses | hi.uses | body.uses, body.lo, body.hi, false);
    }
    n.op = a.text == "argmin" ? Op::ArgMin : Op::ArgMax;
    return make(n, Type::Number, lo.uses | hi.uses | body.uses, std::ceil(lo.lo), std::floor(hi.hi), false);
  }

  const Ast& ast_;
  const KeyValues& keys_;
  Diagnostics& diag_;
  Program& prog_;
  Evaluator eval_;
  const Statement* count_ = nullptr;
  std::map<std::string, const KeyDecl*> key_decl_;
  std::map<std::string, const Statement*> part_statement_;
  std::map<std::string, int> part_index_;
  std::map<std::string, Let> lets_;
  std::map<int, std::string> texts_;
  std::size_t let_slots_ = 0;
  int let_depth_ = 0;
  static constexpr int kMaxLetDepth = 24;
  int var_slots_ = 0;
};

}  // namespace

KeyValues default_key_values(const Ast& ast) {
  KeyValues k;
  for (const KeyDecl& d : ast.keys) {
    if (d.type == "string") k.texts[d.name] = d.default_string;
    else k.numbers[d.name] = d.default_number;
  }
  return k;
}

void check_key_declarations(const Ast& ast, Diagnostics& diag) {
  for (const KeyDecl& k : ast.keys) {
    bool ok_name = !k.name.empty();
    for (char ch : k.name) {
      if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) ok_name = false;
    }
    if (!ok_name) diag.error(k.pos, "key '" + k.name + "': keys are [a-z0-9_]+");
    if (kWorldKeys.count(k.name)) diag.error(k.pos, "key '" + k.name + "' is a key the world file itself defines");
    const bool numeric = k.type == "number" || k.type == "integer";
    if (numeric && !k.has_range) diag.error(k.pos, "key '" + k.name + "' needs its range: in [MIN, MAX]");
    if (!numeric && k.has_range) diag.error(k.pos, "key '" + k.name + "': only number and integer keys have a range");
    if (k.type != "string" && !k.choices.empty()) diag.error(k.pos, "key '" + k.name + "': only string keys have choices");
    if (numeric && k.has_range) {
      if (!(k.min <= k.max)) diag.error(k.pos, "key '" + k.name + "' has min above max");
      else if (!(k.min <= k.default_number && k.default_number <= k.max)) {
        diag.error(k.pos, "key '" + k.name + "': the default is outside its range");
      }
      if (k.type == "integer" && k.default_number != std::floor(k.default_number)) {
        diag.error(k.pos, "key '" + k.name + "': an integer key's default is whole");
      }
    }
    if (k.type == "string" && !k.choices.empty()) {
      bool found = false;
      std::size_t start = 0;
      while (start <= k.choices.size()) {
        const std::size_t bar = k.choices.find('|', start);
        const std::string c = k.choices.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
        if (c == k.default_string) found = true;
        if (bar == std::string::npos) break;
        start = bar + 1;
      }
      if (!found) diag.error(k.pos, "key '" + k.name + "': the default is not one of its choices");
    }
  }
}

bool compile_formula(const Ast& ast, const KeyValues& keys, Diagnostics& diag, Program& out) {
  out = Program{};
  return Compiler(ast, keys, diag, out).run();
}

}  // namespace sixmat::formula
