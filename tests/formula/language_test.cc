// What the notation means (docs/formulas.md section 3), on small entities:
// bonds listed on a grid equal the pair-by-pair rule, <P> in a product,
// ranges, ties, lets, and the road queries without a road.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "formula_factory.h"

namespace sixmat::formula {
namespace {

using Numbers = std::vector<std::pair<std::string, double>>;

// The factory's keys at their defaults, but for the numbers in `set`.
ParamSet params_of(const EntityFactory& f, const Numbers& set) {
  ParamSet params;
  for (const EntityKey& k : f.keys) {
    ParamValue v;
    v.type = k.type;
    v.number = k.default_number;
    v.text = k.default_string;
    for (const auto& [key, x] : set) {
      if (key == k.key) v.number = x;
    }
    params.set(k.key, v);
  }
  return params;
}

std::shared_ptr<Entity> entity(const std::string& text, const Numbers& set = {}) {
  EntityFactory f;
  std::vector<std::string> errors;
  EXPECT_TRUE(make_formula_factory("t.formula", text, f, errors)) << (errors.empty() ? "" : errors[0]);
  if (!errors.empty()) return nullptr;
  PluginError err;
  auto e = f.create(params_of(f, set), err);
  EXPECT_TRUE(e) << err.message;
  return e;
}

struct State {
  Eigen::Matrix3Xd p, v, m, p0;
  explicit State(const Entity& e) {
    const int n = e.particle_count();
    EntityInit init;
    init.p0.setZero(3, n);
    init.m0.setZero(3, n);
    init.d.setZero(n);
    init.memory_is_position.assign(static_cast<std::size_t>(n), 0);
    e.initial_state(init);
    p = init.p0;
    p0 = init.p0;
    m = init.m0;
    v.setZero(3, n);
  }
};

// R of every particle for `s`, with no terrain at all.
Eigen::Matrix3Xd react(Entity& e, const State& s) {
  const int n = e.particle_count();
  WorldView w(s.p.data(), s.v.data(), s.m.data(), s.p0.data(), n, n);
  struct NoRoad : TerrainQueries {
    int count() const override { return 0; }
    int nearest(const Eigen::Vector3d&) const override { return -1; }
    bool any_within(const Eigen::Vector3d&, double) const override { return false; }
    bool any_near_half_line(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override { return false; }
    void visit_box(const Eigen::Vector3d&, const Eigen::Vector3d&, TerrainVisitor&) const override {}
  } none;
  StepContext ctx(w, Block{0, n}, &none, 0, 0.01);
  Eigen::Matrix3Xd r = Eigen::Matrix3Xd::Zero(3, n);
  e.react(ctx, MutableColumns(r.data(), 3, n));
  return r;
}

// A cloud of 400 particles on a jittered grid: the bonds listed on cells
// are exactly the pairs the rule admits, asked one by one.
TEST(FormulaLanguage, GridBondsEqualThePairRuleOnParts) {
  auto e = entity(
      "count = 400\n"
      "key reach : number = 1.3 in [0.1, 5]\n"
      "part left = i < 200\n"
      "part right = 200 <= i\n"
      "p0 = (mod(i, 20) * 0.7 + 0.05 * sin(i * 7), floor(i / 20) * 0.7, 0.3 * cos(i * 3))\n"
      "d = 1\n"
      "b left = <0 < |p0(j) - p0(i)| < reach>\n"
      "b right = <|p0(i) - p0(j)| <= reach> * <i != j> * <mod(j, 3) = 0>\n");
  ASSERT_TRUE(e);
  State s(*e);
  const ConstColumns p0(s.p0.data(), 3, s.p0.cols());
  BondList listed;
  ASSERT_TRUE(e->list_bonds(p0, listed));
  std::set<std::pair<int, int>> from_list, from_pairs;
  for (const auto& en : listed.entries()) from_list.insert({en.row, en.col});
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 400; ++j) {
      if (e->bonded(i, j, p0)) from_pairs.insert({i, j});
    }
  }
  EXPECT_GT(from_pairs.size(), 1000u);
  EXPECT_EQ(from_list, from_pairs);
}

TEST(FormulaLanguage, RulesWithoutADistanceAreAskedPairByPair) {
  auto e = entity("count = 4\np0 = (i, 0, 0)\nd = 1\nb = <i != j>\n");
  ASSERT_TRUE(e);
  State s(*e);
  BondList listed;
  EXPECT_FALSE(e->list_bonds(ConstColumns(s.p0.data(), 3, 4), listed));
  EXPECT_TRUE(e->bonded(0, 3, ConstColumns(s.p0.data(), 3, 4)));
  EXPECT_FALSE(e->bonded(2, 2, ConstColumns(s.p0.data(), 3, 4)));
}

// <P> in a product is 0 where P fails, whatever the other factors hold
// (here 1/0 would be inf, and inf times 0 a NaN).
TEST(FormulaLanguage, AFailingConditionMakesTheProductZero) {
  auto e = entity(
      "count = 3\np0 = (i, 0, 0)\nd = 1\n"
      "R = <i = 1> * exp(1000) * (1, 2, 3) + (0, <i = 2>, 0)\n");
  ASSERT_TRUE(e);
  State s(*e);
  const Eigen::Matrix3Xd r = react(*e, s);
  EXPECT_EQ(r.col(0), Eigen::Vector3d(0, 0, 0));
  EXPECT_FALSE(std::signbit(r(0, 0)));
  EXPECT_TRUE(std::isinf(r(0, 1)));
  EXPECT_EQ(r.col(2), Eigen::Vector3d(0, 1, 0));
}

// argmax and argmin keep the lowest index on ties; sums run in ascending k;
// min/max of two follow std::min/std::max; lets of i are per particle.
TEST(FormulaLanguage, RangesTiesAndLets) {
  auto e = entity(
      "count = 6\n"
      "p0 = (i, mod(i, 3), 0)\n"
      "d = 1\n"
      "let top = argmax(k = 0..5, p(k, 2))\n"
      "let bottom = argmin(k = 0..5, p(k, 2))\n"
      "let twice = 2 * i\n"
      "R = (top, bottom, sum(k = 0..i, k) + twice + max(min(i, 3), 1))\n"
      "observe top = top\n");
  ASSERT_TRUE(e);
  State s(*e);
  const Eigen::Matrix3Xd r = react(*e, s);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r(0, i), 2.0);  // y = 2 first at particle 2
    EXPECT_EQ(r(1, i), 0.0);
    EXPECT_EQ(r(2, i), i * (i + 1) / 2 + 2 * i + std::max(std::min(i, 3), 1));
  }
  ASSERT_EQ(e->observable_count(), 1);
  EXPECT_STREQ(e->observable_name(0), "top");
  EXPECT_EQ(e->observable(0), 2.0);
}

// With no road, nearest_road(x) is x (no pull), road_within and road_beam fail.
TEST(FormulaLanguage, RoadQueriesWithoutARoad) {
  auto e = entity(
      "count = 2\np0 = (i, 1, 2)\nd = 1\n"
      "R = nearest_road(p(i)) - p(i) + (<road_within(p(i), 5)>, <road_beam(p(i), (0, -1, 0), 5)>, 1)\n");
  ASSERT_TRUE(e);
  State s(*e);
  const Eigen::Matrix3Xd r = react(*e, s);
  EXPECT_EQ(r.col(0), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(r.col(1), Eigen::Vector3d(0, 0, 1));
}

// Keys reach the formulas: the same file with another value.
TEST(FormulaLanguage, KeysAreConstantsOfTheCompile) {
  const char* text = "count = 1\nkey g : number = 2 in [0, 10]\np0 = (0, 0, 0)\nd = 1\nR = (0, -g, 0)\n";
  auto a = entity(text);
  auto b = entity(text, {{"g", 7}});
  ASSERT_TRUE(a && b);
  State s(*a);
  EXPECT_EQ(react(*a, s)(1, 0), -2.0);
  EXPECT_EQ(react(*b, s)(1, 0), -7.0);
}

// An index fine for the defaults but outside the entity for a key's value
// is refused when the entity is made, with the place.
TEST(FormulaLanguage, IndexBoundsFollowTheKeys) {
  EntityFactory f;
  std::vector<std::string> errors;
  ASSERT_TRUE(make_formula_factory("t.formula",
                                   "key n : integer = 4 in [1, 10]\ncount = 4\np0 = (i, 0, 0)\nd = 1\n"
                                   "R = p(n - 1) - p(i)\n",
                                   f, errors));
  PluginError err;
  EXPECT_FALSE(f.create(params_of(f, {{"n", 9}}), err));
  EXPECT_NE(err.message.find("t.formula:5:7: index outside the entity: it can be 8..8"), std::string::npos)
      << err.message;
}

}  // namespace
}  // namespace sixmat::formula
