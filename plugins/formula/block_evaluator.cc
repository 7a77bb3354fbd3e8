#include "block_evaluator.h"

#include <cmath>
#include <cstring>

namespace sixmat::formula {

namespace {

constexpr std::size_t kChunkBytes = 1 << 16;

double component(const Value& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

int index_of(double x, int count) {
  if (!(x >= 0.0 && x < static_cast<double>(count))) return 0;
  return static_cast<int>(x);
}

const double* source(const Node& n, const Frame& f) {
  return n.op == Op::P ? f.p : n.op == Op::V ? f.v : n.op == Op::M ? f.m : f.p0;
}

Value column(const double* a, int k) {
  const double* c = a + 3 * static_cast<std::ptrdiff_t>(k);
  return {c[0], c[1], c[2]};
}

// An operand: one value per element (step 1) or one for all (step 0).
struct Operand {
  const Value* v;
  int step;
  const Value& operator[](int e) const { return v[e * step]; }
};

template <Op kOp>
void apply_each(Operand a, Operand b, Operand c, Value* out, int n) {
  Node nd;
  nd.op = kOp;
  for (int e = 0; e < n; ++e) out[e] = apply(nd, a[e], b[e], c[e]);
}

}  // namespace

unsigned char* BlockEvaluator::Arena::take_slow(std::size_t bytes) {
  // A later chunk with room (after a release), else a new last chunk.
  std::size_t start = 0;
  for (std::size_t c = 0; c < chunks_.size(); ++c) {
    const std::size_t end = start + sizes_[c];
    const std::size_t at = std::max(used_, start);
    if (used_ < end && at + bytes <= end) {
      used_ = at + bytes;
      return chunks_[c].get() + (at - start);
    }
    start = end;
  }
  const std::size_t size = std::max(kChunkBytes, bytes);
  chunks_.push_back(std::make_unique<unsigned char[]>(size));
  sizes_.push_back(size);
  last_start_ = total_;
  total_ += size;
  used_ = last_start_ + bytes;
  return chunks_.back().get();
}

BlockEvaluator::BlockEvaluator(const Program& prog, const Evaluator& scalar)
    : prog_(prog), scalar_(scalar), varying_(prog.nodes.size(), 0), scalar_only_(prog.nodes.size(), 0) {
  // Kids come before their parents in the array, so one pass in order sees
  // every kid decided.
  for (std::size_t k = 0; k < prog.nodes.size(); ++k) {
    const Node& n = prog.nodes[k];
    bool v = false;
    switch (n.op) {
      case Op::I:
      case Op::J:
      case Op::Var: v = true; break;
      case Op::Let: v = n.c != 0; break;
      case Op::Sum:
      case Op::MinOver:
      case Op::MaxOver:
      case Op::ArgMin:
      case Op::ArgMax:
        v = true;  // a reduction not made once per call runs per particle
        scalar_only_[k] = 1;
        break;
      default:
        for (int kid : {n.a, n.b, n.c}) {
          if (kid >= 0 && varying_[static_cast<std::size_t>(kid)]) v = true;
        }
    }
    varying_[k] = v ? 1 : 0;
  }
  // Values that depend on i and the keys alone (`15 <= i < 45`, `<i = 60>`)
  // are tables made once; the largest such subtrees only, within a budget.
  std::vector<std::uint8_t> of_i(prog.nodes.size(), 0);
  for (std::size_t k = 0; k < prog.nodes.size(); ++k) {
    const Node& n = prog.nodes[k];
    bool pure = n.op == Op::Const || n.op == Op::I;
    if (!pure) {
      switch (n.op) {
        case Op::P: case Op::V: case Op::M: case Op::P0: case Op::J: case Op::Var: case Op::Let:
        case Op::Sum: case Op::MinOver: case Op::MaxOver: case Op::ArgMin: case Op::ArgMax:
        case Op::NearestRoad: case Op::RoadWithin: case Op::RoadBeam:
          break;
        default:
          pure = true;
          for (int kid : {n.a, n.b, n.c}) {
            if (kid >= 0 && !of_i[static_cast<std::size_t>(kid)]) pure = false;
          }
          if (n.op == Op::Comp || n.op == Op::PartTest) pure = of_i[static_cast<std::size_t>(n.a)] != 0;
      }
    }
    of_i[k] = pure ? 1 : 0;
  }
  table_of_.assign(prog.nodes.size(), -1);
  std::vector<std::uint8_t> used_by_other(prog.nodes.size(), 0);  // a kid of an of-i node
  for (std::size_t k = 0; k < prog.nodes.size(); ++k) {
    const Node& n = prog.nodes[k];
    if (!of_i[k]) continue;
    const bool cparam = n.op == Op::Comp || n.op == Op::PartTest;
    for (int kid : {n.a, n.b, cparam ? -1 : n.c}) {
      if (kid >= 0) used_by_other[static_cast<std::size_t>(kid)] = 1;
    }
  }
  const std::size_t budget = std::size_t{1} << 20;
  std::size_t cells = 0;
  Frame f(prog);
  f.new_call();
  for (std::size_t k = 0; k < prog.nodes.size(); ++k) {
    const Node& n = prog.nodes[k];
    if (!of_i[k] || !varying_[k] || used_by_other[k] || n.op == Op::I || n.op == Op::Const) continue;
    if (cells + static_cast<std::size_t>(prog.count) > budget) break;
    std::vector<Value> table(static_cast<std::size_t>(prog.count));
    for (int i = 0; i < prog.count; ++i) {
      f.i = i;
      f.new_particle();
      table[static_cast<std::size_t>(i)] = scalar_.eval(static_cast<int>(k), f);
    }
    cells += table.size();
    table_of_[k] = static_cast<int>(tables_.size());
    tables_.push_back(std::move(table));
  }
}

void BlockEvaluator::scalar_each(int node, const int* idx, int n, Value* out, Frame& f) {
  if (bound_ >= 0) {  // lists of k: i stays, and so do the lets of i
    double& k = f.vars[static_cast<std::size_t>(bound_)];
    for (int e = 0; e < n; ++e) {
      k = idx[e];
      out[e] = scalar_.eval(node, f);
    }
    return;
  }
  for (int e = 0; e < n; ++e) {
    f.i = idx[e];
    f.new_particle();
    out[e] = scalar_.eval(node, f);
  }
}

Value BlockEvaluator::reduce(int id, Frame& f) {
  const Node& nd = prog_.nodes[static_cast<std::size_t>(id)];
  const double lo = std::ceil(scalar_.eval(nd.a, f).x), hi = std::floor(scalar_.eval(nd.b, f).x);
  if (!(lo <= hi)) return {};
  const std::size_t mark = arena_.mark();
  const int n = static_cast<int>(hi - lo) + 1;  // the compiler bounds the range to 10^7 values
  int* ks = arena_.take<int>(static_cast<std::size_t>(n));
  for (int e = 0; e < n; ++e) ks[e] = static_cast<int>(lo) + e;
  Value* x = arena_.take<Value>(static_cast<std::size_t>(n));
  const int saved = bound_;
  const double saved_k = f.vars[static_cast<std::size_t>(nd.d)];
  bound_ = nd.d;
  eval(nd.c, ks, n, x, f);
  bound_ = saved;
  f.vars[static_cast<std::size_t>(nd.d)] = saved_k;
  // Folded as the one-particle evaluator folds: from 0, in ascending k; ties to the first.
  Value acc{};
  double best = 0.0;
  for (int e = 0; e < n; ++e) {
    if (nd.op == Op::Sum) {
      acc = {acc.x + x[e].x, acc.y + x[e].y, acc.z + x[e].z};
    } else {
      const bool lower = nd.op == Op::MinOver || nd.op == Op::ArgMin;
      if (e == 0 || (lower ? x[e].x < best : x[e].x > best)) {
        best = x[e].x;
        acc.x = nd.op == Op::MinOver || nd.op == Op::MaxOver ? x[e].x : static_cast<double>(ks[e]);
      }
    }
  }
  arena_.release(mark);
  return acc;
}

void BlockEvaluator::eval(int id, const int* idx, int n, Value* out, Frame& f) {
  if (n <= 0) return;
  const auto k = static_cast<std::size_t>(id);
  const Node& nd = prog_.nodes[k];
  if (!varying_[k]) {
    const Value x = scalar_.eval(id, f);
    for (int e = 0; e < n; ++e) out[e] = x;
    return;
  }
  if (const int t = table_of_[k]; t >= 0 && bound_ < 0) {
    const Value* table = tables_[static_cast<std::size_t>(t)].data();
    for (int e = 0; e < n; ++e) out[e] = table[idx[e]];
    return;
  }
  if (bound_ >= 0 && nd.op == Op::I) {
    for (int e = 0; e < n; ++e) out[e] = {f.i, 0, 0};
    return;
  }
  if (nd.op == Op::Var) {
    const bool listed = nd.a == bound_;
    for (int e = 0; e < n; ++e) out[e] = {listed ? static_cast<double>(idx[e]) : f.vars[static_cast<std::size_t>(nd.a)], 0, 0};
    return;
  }
  if (scalar_only_[k] || nd.op == Op::J || n < kSmallList) {
    scalar_each(id, idx, n, out, f);
    return;
  }
  const std::size_t mark = arena_.mark();
  auto kid = [&](int which) {
    Value* buf = arena_.take<Value>(static_cast<std::size_t>(n));
    eval(which, idx, n, buf, f);
    return buf;
  };
  // A kid the same for every element is computed once and read with step 0.
  auto operand = [&](int which) -> Operand {
    if (which < 0 || !varying_[static_cast<std::size_t>(which)]) {
      Value* one = arena_.take<Value>(1);
      *one = which < 0 ? Value{} : scalar_.eval(which, f);
      return {one, 0};
    }
    return {kid(which), 1};
  };
  const int count = prog_.count;
  // Node `which` is the variable the list holds (i, or the bound index).
  auto lists = [&](int which) {
    const Node& w = prog_.nodes[static_cast<std::size_t>(which)];
    return bound_ < 0 ? w.op == Op::I : (w.op == Op::Var && w.a == bound_);
  };

  switch (nd.op) {
    case Op::I:
      for (int e = 0; e < n; ++e) out[e] = {static_cast<double>(idx[e]), 0, 0};
      break;
    case Op::Let: eval(nd.b, idx, n, out, f); break;
    case Op::P:
    case Op::V:
    case Op::M:
    case Op::P0: {
      const double* src = source(nd, f);
      if (lists(nd.a)) {  // the list's own particles: no index values
        for (int e = 0; e < n; ++e) out[e] = column(src, idx[e]);
        break;
      }
      const Value* a = kid(nd.a);
      for (int e = 0; e < n; ++e) out[e] = column(src, index_of(a[e].x, count));
      break;
    }
    case Op::Comp: {
      const Node& v = prog_.nodes[static_cast<std::size_t>(nd.a)];
      const bool own = (v.op == Op::P || v.op == Op::V || v.op == Op::M || v.op == Op::P0) && lists(v.a);
      if (own) {  // p(i, 2) and the like: one read per element
        const double* src = source(v, f) + nd.c;
        for (int e = 0; e < n; ++e) out[e] = {src[3 * static_cast<std::ptrdiff_t>(idx[e])], 0, 0};
        break;
      }
      const Value* a = kid(nd.a);
      for (int e = 0; e < n; ++e) out[e] = {component(a[e], nd.c), 0, 0};
      break;
    }
    case Op::MakeVec: {
      const Value* a = kid(nd.a);
      const Value* b = kid(nd.b);
      const Value* c = kid(nd.c);
      for (int e = 0; e < n; ++e) out[e] = {a[e].x, b[e].x, c[e].x};
      break;
    }
    case Op::Select: {
      const Value* c = kid(nd.a);
      int* yes = arena_.take<int>(static_cast<std::size_t>(n));
      int* no = arena_.take<int>(static_cast<std::size_t>(n));
      int ny = 0, nn = 0;
      for (int e = 0; e < n; ++e) {
        if (c[e].x != 0.0) yes[ny++] = idx[e];
        else no[nn++] = idx[e];
      }
      auto branch = [&](int which, const int* list, int m) -> Operand {
        if (m == 0) return {nullptr, 0};
        if (!varying_[static_cast<std::size_t>(which)]) {
          Value* one = arena_.take<Value>(1);
          *one = scalar_.eval(which, f);
          return {one, 0};
        }
        Value* buf = arena_.take<Value>(static_cast<std::size_t>(m));
        eval(which, list, m, buf, f);
        return {buf, 1};
      };
      const Operand vy = branch(nd.b, yes, ny);
      const Operand vn = branch(nd.c, no, nn);
      int a = 0, b = 0;
      for (int e = 0; e < n; ++e) out[e] = c[e].x != 0.0 ? vy[a++] : vn[b++];
      break;
    }
    case Op::And:
    case Op::Or: {
      const Value* a = kid(nd.a);
      const bool is_and = nd.op == Op::And;
      int* rest = arena_.take<int>(static_cast<std::size_t>(n));
      int nr = 0;
      for (int e = 0; e < n; ++e) {
        if ((a[e].x != 0.0) == is_and) rest[nr++] = idx[e];
      }
      Value* vb = arena_.take<Value>(static_cast<std::size_t>(nr > 0 ? nr : 1));
      eval(nd.b, rest, nr, vb, f);
      int r = 0;
      for (int e = 0; e < n; ++e) {
        const bool first = a[e].x != 0.0;
        const bool value = first == is_and ? vb[r++].x != 0.0 : first;
        out[e] = {value ? 1.0 : 0.0, 0, 0};
      }
      break;
    }
    case Op::PartTest: {
      const Value* a = kid(nd.a);
      const auto& members = prog_.part_members[static_cast<std::size_t>(nd.c)];
      for (int e = 0; e < n; ++e) {
        const double x = a[e].x;
        const bool in = x >= 0.0 && x < static_cast<double>(members.size()) && x == std::floor(x) &&
                        members[static_cast<std::size_t>(x)];
        out[e] = {in ? 1.0 : 0.0, 0, 0};
      }
      break;
    }
    case Op::NearestRoad:
    case Op::RoadWithin:
    case Op::RoadBeam:
    case Op::Sum:
    case Op::MinOver:
    case Op::MaxOver:
    case Op::ArgMin:
    case Op::ArgMax:
    case Op::Const:
    case Op::J:
    case Op::Var:
      scalar_each(id, idx, n, out, f);
      break;
    default: {
      // Arithmetic and functions: apply() on the kids' values, element by
      // element (the same operations as one particle, the same bits), with
      // the operation chosen once per list.
      const Operand a = operand(nd.a), b = operand(nd.b), c = operand(nd.c);
      switch (nd.op) {
#define SIXMAT_FORMULA_LOOP(OP) \
  case Op::OP:                  \
    apply_each<Op::OP>(a, b, c, out, n); \
    break;
        SIXMAT_FORMULA_LOOP(Neg)
        SIXMAT_FORMULA_LOOP(Add)
        SIXMAT_FORMULA_LOOP(Sub)
        SIXMAT_FORMULA_LOOP(Mul)
        SIXMAT_FORMULA_LOOP(Div)
        SIXMAT_FORMULA_LOOP(MulSV)
        SIXMAT_FORMULA_LOOP(MulVS)
        SIXMAT_FORMULA_LOOP(DivVS)
        SIXMAT_FORMULA_LOOP(Not)
        SIXMAT_FORMULA_LOOP(Lt)
        SIXMAT_FORMULA_LOOP(Le)
        SIXMAT_FORMULA_LOOP(Gt)
        SIXMAT_FORMULA_LOOP(Ge)
        SIXMAT_FORMULA_LOOP(Eq)
        SIXMAT_FORMULA_LOOP(Ne)
        SIXMAT_FORMULA_LOOP(Length)
        SIXMAT_FORMULA_LOOP(Norm)
        SIXMAT_FORMULA_LOOP(Dot)
        SIXMAT_FORMULA_LOOP(Cross)
        SIXMAT_FORMULA_LOOP(MakeVec)
#undef SIXMAT_FORMULA_LOOP
        default:
          for (int e = 0; e < n; ++e) out[e] = apply(nd, a[e], b[e], c[e]);
      }
    }
  }
  arena_.release(mark);
}

}  // namespace sixmat::formula
