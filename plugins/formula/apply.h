// The arithmetic of one node on its operands' values, shared by the
// one-particle and the block evaluator so that both round alike: each
// operation as the formula prints it, component by component.
#pragma once

#include <cmath>

#include "program.h"

namespace sixmat::formula {

struct Value {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The paper's norm, with zero for the zero vector (docs/model.md section 8).
inline Value norm_of(const Value& v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (len == 0.0) return {};
  return {v.x / len, v.y / len, v.z / len};
}

/// Node `n`'s value from its operands a, b, c (operations without a lazy
/// operand or a read of the state).
[[gnu::always_inline]] inline Value apply(const Node& n, const Value& a, const Value& b, const Value& c) {
  switch (n.op) {
    case Op::Neg: return {-a.x, -a.y, -a.z};
    case Op::Add: return {a.x + b.x, a.y + b.y, a.z + b.z};
    case Op::Sub: return {a.x - b.x, a.y - b.y, a.z - b.z};
    case Op::Mul: return {a.x * b.x, 0, 0};
    case Op::Div: return {a.x / b.x, 0, 0};
    case Op::MulSV: return {a.x * b.x, a.x * b.y, a.x * b.z};
    case Op::MulVS: return {a.x * b.x, a.y * b.x, a.z * b.x};
    case Op::DivVS: return {a.x / b.x, a.y / b.x, a.z / b.x};
    case Op::Not: return {a.x != 0.0 ? 0.0 : 1.0, 0, 0};
    case Op::Lt: return {a.x < b.x ? 1.0 : 0.0, 0, 0};
    case Op::Le: return {a.x <= b.x ? 1.0 : 0.0, 0, 0};
    case Op::Gt: return {a.x > b.x ? 1.0 : 0.0, 0, 0};
    case Op::Ge: return {a.x >= b.x ? 1.0 : 0.0, 0, 0};
    case Op::Eq: return {a.x == b.x ? 1.0 : 0.0, 0, 0};
    case Op::Ne: return {a.x != b.x ? 1.0 : 0.0, 0, 0};
    case Op::Sqrt: return {std::sqrt(a.x), 0, 0};
    case Op::Sin: return {std::sin(a.x), 0, 0};
    case Op::Cos: return {std::cos(a.x), 0, 0};
    case Op::Tan: return {std::tan(a.x), 0, 0};
    case Op::Exp: return {std::exp(a.x), 0, 0};
    case Op::Log: return {std::log(a.x), 0, 0};
    case Op::Abs: return {std::fabs(a.x), 0, 0};
    case Op::Floor: return {std::floor(a.x), 0, 0};
    case Op::Mod: {
      double r = std::fmod(a.x, b.x);
      if (r < 0.0) r += b.x;
      return {r, 0, 0};
    }
    case Op::Min2: return {b.x < a.x ? b.x : a.x, 0, 0};  // std::min(a, b)
    case Op::Max2: return {a.x < b.x ? b.x : a.x, 0, 0};  // std::max(a, b)
    case Op::Atan2: return {std::atan2(a.x, b.x), 0, 0};
    case Op::Pow: return {std::pow(a.x, b.x), 0, 0};
    case Op::Length: return {std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z), 0, 0};
    case Op::Norm: return norm_of(a);
    case Op::Dot: return {a.x * b.x + a.y * b.y + a.z * b.z, 0, 0};
    case Op::Cross: return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    case Op::MakeVec: return {a.x, b.x, c.x};
    default: return {};
  }
}

}  // namespace sixmat::formula
