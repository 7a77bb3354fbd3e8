#include "evaluator.h"

#include <cmath>

#include "block_evaluator.h"

namespace sixmat::formula {

namespace {

double component(const Value& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// An index the compiler proved inside the entity; anything else reads as
// particle 0 (never out of the block, even for a NaN).
int index_of(double x, int count) {
  if (!(x >= 0.0 && x < static_cast<double>(count))) return 0;
  return static_cast<int>(x);
}

Value column(const double* a, int k) {
  const double* c = a + 3 * static_cast<std::ptrdiff_t>(k);
  return {c[0], c[1], c[2]};
}

}  // namespace

Value Evaluator::eval(int id, Frame& f) const {
  const Node& n = prog_.nodes[static_cast<std::size_t>(id)];
  switch (n.op) {
    case Op::Const: return {n.k[0], n.k[1], n.k[2]};
    case Op::I: return {f.i, 0, 0};
    case Op::J: return {f.j, 0, 0};
    case Op::Var: return {f.vars[static_cast<std::size_t>(n.a)], 0, 0};
    case Op::Let: {
      const auto slot = static_cast<std::size_t>(n.a);
      const std::uint64_t want = n.c ? f.particle_stamp : f.call_stamp;
      if (f.let_stamp[slot] != want) {
        f.lets[slot] = eval(n.b, f);
        f.let_stamp[slot] = want;
      }
      return f.lets[slot];
    }
    case Op::P: return column(f.p, index_of(eval(n.a, f).x, prog_.count));
    case Op::V: return column(f.v, index_of(eval(n.a, f).x, prog_.count));
    case Op::M: return column(f.m, index_of(eval(n.a, f).x, prog_.count));
    case Op::P0: return column(f.p0, index_of(eval(n.a, f).x, prog_.count));
    case Op::Comp: return {component(eval(n.a, f), n.c), 0, 0};
    case Op::MakeVec: return {eval(n.a, f).x, eval(n.b, f).x, eval(n.c, f).x};
    case Op::And: return {eval(n.a, f).x != 0.0 && eval(n.b, f).x != 0.0 ? 1.0 : 0.0, 0, 0};
    case Op::Or: return {eval(n.a, f).x != 0.0 || eval(n.b, f).x != 0.0 ? 1.0 : 0.0, 0, 0};
    case Op::Select: return eval(n.a, f).x != 0.0 ? eval(n.b, f) : eval(n.c, f);
    case Op::Sum:
    case Op::MinOver:
    case Op::MaxOver:
    case Op::ArgMin:
    case Op::ArgMax: {
      if (f.block) return f.block->reduce(id, f);
      const double lo = std::ceil(eval(n.a, f).x), hi = std::floor(eval(n.b, f).x);
      double& var = f.vars[static_cast<std::size_t>(n.d)];
      Value acc{};
      double best = 0.0;
      bool first = true;
      // The compiler bounds the range; the count guards a NaN bound.
      for (double k = lo; k <= hi; k += 1.0) {
        var = k;
        const Value x = eval(n.c, f);
        if (n.op == Op::Sum) {
          acc = {acc.x + x.x, acc.y + x.y, acc.z + x.z};
        } else {
          // Strict comparisons: the first (lowest k) wins a tie.
          const bool better = first || (n.op == Op::MinOver || n.op == Op::ArgMin ? x.x < best : x.x > best);
          if (better) {
            best = x.x;
            acc.x = n.op == Op::MinOver || n.op == Op::MaxOver ? x.x : k;
          }
          first = false;
        }
      }
      return acc;
    }
    case Op::PartTest: {
      const double x = eval(n.a, f).x;
      const auto& members = prog_.part_members[static_cast<std::size_t>(n.c)];
      if (!(x >= 0.0 && x < static_cast<double>(members.size())) || x != std::floor(x)) return {0, 0, 0};
      return {members[static_cast<std::size_t>(x)] ? 1.0 : 0.0, 0, 0};
    }
    case Op::NearestRoad: {
      const Value x = eval(n.a, f);
      const int k = f.terrain ? f.terrain->nearest(Eigen::Vector3d(x.x, x.y, x.z)) : -1;
      return k >= 0 && f.world_p ? column(f.world_p, k) : x;
    }
    case Op::RoadWithin: {
      const Value x = eval(n.a, f);
      const double r = eval(n.b, f).x;
      return {f.terrain && f.terrain->any_within(Eigen::Vector3d(x.x, x.y, x.z), r) ? 1.0 : 0.0, 0, 0};
    }
    case Op::RoadBeam: {
      const Value o = eval(n.a, f), u = eval(n.b, f);
      const double r = eval(n.c, f).x;
      const bool hit = f.terrain && f.terrain->any_near_half_line(Eigen::Vector3d(o.x, o.y, o.z),
                                                                  Eigen::Vector3d(u.x, u.y, u.z), r);
      return {hit ? 1.0 : 0.0, 0, 0};
    }
    default: break;
  }
  const Value a = n.a >= 0 ? eval(n.a, f) : Value{};
  const Value b = n.b >= 0 ? eval(n.b, f) : Value{};
  const Value c = n.c >= 0 ? eval(n.c, f) : Value{};
  return apply(n, a, b, c);
}

}  // namespace sixmat::formula
