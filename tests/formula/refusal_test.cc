// A corrupted formula file is refused before anything runs, every error at
// once, each as file:line:col with the line and a caret under the place.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formula_factory.h"

namespace sixmat::formula {
namespace {

// A small valid entity; each test breaks one line of it.
const char* kGood =
    "count = 3\n"
    "key gain : number = 1 in [0, 10]\n"
    "p0 = (i, 0, 0)\n"
    "d = 0.9\n"
    "R = gain * (p(0) - p(i))\n";

std::vector<std::string> refusals(const std::string& text) {
  EntityFactory f;
  std::vector<std::string> errors;
  const bool ok = make_formula_factory("bad.formula", text, f, errors);
  EXPECT_EQ(ok, errors.empty());
  return errors;
}

std::string replaced(const std::string& what, const std::string& with) {
  std::string s = kGood;
  const auto at = s.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return s.replace(at, what.size(), with);
}

// One message, at line:col, saying `words`, with the caret under column col.
void expect_one(const std::string& text, int line, int col, const std::string& words) {
  const std::vector<std::string> errors = refusals(text);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? "accepted" : errors[0] + "\n" + errors.back());
  const std::string& m = errors[0];
  const std::string at = "bad.formula:" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  EXPECT_EQ(m.rfind(at, 0), 0u) << m;
  EXPECT_NE(m.find(words), std::string::npos) << m;
  const std::string caret = "\n    " + std::string(static_cast<std::size_t>(col - 1), ' ') + "^";
  EXPECT_NE(m.find(caret), std::string::npos) << m;
}

TEST(FormulaRefusals, TheGoodFileIsAccepted) { EXPECT_TRUE(refusals(kGood).empty()); }

TEST(FormulaRefusals, StrayOperator) {
  expect_one(replaced("R = gain * (p(0)", "R = gain * * (p(0)"), 5, 12, "expected a value, found '*'");
}

TEST(FormulaRefusals, MissingOperator) {
  expect_one(replaced("d = 0.9", "d = 0.9 0.1"), 4, 9, "a missing operator");
}

TEST(FormulaRefusals, UnknownName) {
  expect_one(replaced("R = gain", "R = gian"), 5, 5, "unknown name 'gian'");
}

TEST(FormulaRefusals, UnknownFunction) {
  expect_one(replaced("d = 0.9", "d = sqr(0.81)"), 4, 5, "unknown function 'sqr'");
}

TEST(FormulaRefusals, UnbalancedOpeningBracket) {
  expect_one(replaced("R = gain * (p(0)", "R = gain * ((p(0)"), 5, 12, "unbalanced bracket");
}

TEST(FormulaRefusals, UnbalancedClosingBracket) {
  expect_one(replaced("d = 0.9", "d = 0.9)"), 4, 8, "unbalanced bracket: no '(' opens this ')'");
}

TEST(FormulaRefusals, UnbalancedCondition) {
  expect_one(replaced("d = 0.9", "d = 0.9 * <i < 2"), 4, 11, "unbalanced bracket");
}

TEST(FormulaRefusals, VectorWhereANumberIsWanted) {
  expect_one(replaced("d = 0.9", "d = (0.9, 0, 0)"), 4, 5, "type mismatch: a number is wanted here, this is a vector");
}

TEST(FormulaRefusals, NumberPlusVector) {
  expect_one(replaced("R = gain * (p(0) - p(i))", "R = gain + (p(0) - p(i))"), 5, 10, "type mismatch");
}

TEST(FormulaRefusals, ConditionWhereANumberIsWanted) {
  expect_one(replaced("d = 0.9", "d = 0.9 * (i < 2)"), 4, 12, "write <...>");
}

TEST(FormulaRefusals, IndexOutsideTheEntity) {
  expect_one(replaced("p(0) - p(i)", "p(0) - p(i + 1)"), 5, 22, "index outside the entity: it can be 1..3, the particles are 0..2");
}

TEST(FormulaRefusals, IndexFromTheState) {
  expect_one(replaced("p(0) - p(i)", "p(0) - p(m(0, 1))"), 5, 22, "cannot be bounded");
}

TEST(FormulaRefusals, DivisionThatCanBeByZero) {
  expect_one(replaced("d = 0.9", "d = 0.9 / (i - 1)"), 4, 12, "a division that can be by zero");
}

TEST(FormulaRefusals, DivisionByTheState) {
  expect_one(replaced("R = gain * (p(0) - p(i))", "R = (p(0) - p(i)) / p(i, 1)"), 5, 21, "a division that can be by zero");
}

TEST(FormulaRefusals, StateInAStartingValue) {
  expect_one(replaced("d = 0.9", "d = p(i, 1)"), 4, 5, "p cannot be read in d");
}

TEST(FormulaRefusals, UnknownStatement) {
  expect_one(replaced("d = 0.9", "damping = 0.9"), 4, 1, "unknown statement 'damping'");
}

TEST(FormulaRefusals, KeyOutsideItsRange) {
  expect_one(replaced("[0, 10]", "[2, 10]"), 2, 5, "the default is outside its range");
}

TEST(FormulaRefusals, MissingRule) {
  const std::vector<std::string> errors = refusals(replaced("d = 0.9\n", ""));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("particle 0 has no d rule"), std::string::npos) << errors[0];
}

// Every error of the file in one refusal, in the order of the file.
TEST(FormulaRefusals, AllErrorsAtOnce) {
  const std::string both = "count = 3\nkey gain : number = 1 in [0, 10]\np0 = (i, 0, 0)\nd = (1, 0, 0)\n"
                           "R = gian * (p(0) - p(i + 5))\n";
  const std::vector<std::string> errors = refusals(both);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].rfind("bad.formula:4:5: type mismatch", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("bad.formula:5:5: unknown name 'gian'", 0), 0u) << errors[1];
  EXPECT_EQ(errors[2].rfind("bad.formula:5:22: index outside", 0), 0u) << errors[2];
}

// Hostile sizes: deep nesting, a huge file, a stray byte, an unclosed string.
TEST(FormulaRefusals, NestingTooDeep) {
  const std::string deep = "count = 1\np0 = (0, 0, 0)\nd = " + std::string(5000, '(') + "1" + std::string(5000, ')') + "\n";
  const std::vector<std::string> errors = refusals(deep);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("nesting deeper than 64 levels"), std::string::npos) << errors[0];
}

// A chain without brackets and lets through lets are bounded too: the
// compiler and the evaluator walk them recursively.
TEST(FormulaRefusals, LongChainsAndLetChains) {
  std::string chain = "count = 1\np0 = (0, 0, 0)\nd = 1";
  for (int k = 0; k < 20000; ++k) chain += " + 1";
  const std::vector<std::string> long_chain = refusals(chain + "\n");
  ASSERT_FALSE(long_chain.empty());
  EXPECT_NE(long_chain[0].find("operations deep"), std::string::npos) << long_chain[0];
  std::string lets = "count = 1\np0 = (0, 0, 0)\nlet a0 = 1\n";
  for (int k = 1; k < 5000; ++k) lets += "let a" + std::to_string(k) + " = a" + std::to_string(k - 1) + " + 1\n";
  const std::vector<std::string> let_chain = refusals(lets + "d = a4999\n");
  ASSERT_FALSE(let_chain.empty());
  EXPECT_NE(let_chain[0].find("lets in a row"), std::string::npos) << let_chain[0];
}

TEST(FormulaRefusals, TooLarge) {
  const std::vector<std::string> errors = refusals(std::string(kMaxFormulaBytes + 1, ' '));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("the limit is"), std::string::npos);
}

TEST(FormulaRefusals, StrayByteAndOpenString) {
  expect_one(replaced("d = 0.9", "d = 0.9 $"), 4, 9, "unexpected character '$'");
  expect_one(replaced("d = 0.9", "d = \"0.9"), 4, 5, "a string without its closing");
}

TEST(FormulaRefusals, CountOutOfBounds) {
  expect_one(replaced("count = 3", "count = 0"), 1, 9, "count is 0");
  expect_one(replaced("count = 3", "count = 2.5"), 1, 9, "count is 2.5");
}

}  // namespace
}  // namespace sixmat::formula
