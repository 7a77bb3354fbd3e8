// A formula entity compiled for one set of key values (compiler.h): flat
// arrays of typed nodes the evaluator walks, the rule each particle uses and
// the tables of its parts. Made once at load, read-only afterwards.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sixmat::formula {

enum class Op : std::uint8_t {
  Const,      // k
  I,          // the particle i
  J,          // the partner j (b and c)
  Var,        // a bound index of sum/min/max/argmin/argmax (slot a)
  Let,        // a let (slot a, value node b)
  P, V, M, P0,            // own particle a's vector
  Comp,       // component c of vector a
  MakeVec,    // (a, b, c)
  Neg, Add, Sub, Mul, Div,  // by the node's and the operands' shapes
  MulSV, MulVS, DivVS,
  Not, And, Or,           // booleans as 0/1, And/Or lazy
  Lt, Le, Gt, Ge, Eq, Ne,
  Select,     // a ? b : c, lazy
  Sqrt, Sin, Cos, Tan, Exp, Log, Abs, Floor, Mod, Min2, Max2, Atan2, Pow,
  Length, Norm, Dot, Cross,
  Sum, MinOver, MaxOver, ArgMin, ArgMax,  // var slot d, range a..b, body c
  PartTest,   // part c contains particle a
  NearestRoad, RoadWithin, RoadBeam,
};

struct Node {
  Op op = Op::Const;
  bool vec = false;  // the value is a vector (else a number; booleans are 0 or 1)
  int a = -1, b = -1, c = -1, d = -1;
  std::array<double, 3> k{0.0, 0.0, 0.0};
};

/// A rule per particle: the node of each (-1 where the rule has no value).
struct Program {
  int count = 0;
  std::vector<Node> nodes;
  int let_count = 0;
  int var_count = 0;
  std::vector<std::string> part_names;
  std::vector<std::vector<std::uint8_t>> part_members;  // [part][i]
  // Per particle, the node of each rule (-1: none).
  std::vector<int> p0, m0, d, memory_is_position, b, c_own, c_road, c_other, R, M;
  // The distance below which b can hold, per particle (for listing bonds on
  // a grid); 0 when some rule of b has no such bound.
  double bond_reach = 0.0;
  std::vector<std::string> observable_names;
  std::vector<int> observables;
};

}  // namespace sixmat::formula
