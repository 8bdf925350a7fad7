#include <doctest/doctest.h>

#include "algebra/algebra.hpp"
#include "support/rng.hpp"
#include "algebra/task_expr.hpp"

using namespace ta;

namespace {

const std::vector<std::string> kNames{"L", "T"};

std::string canon(const std::string& s) { return print_expr(parse_expr(s, kNames), kNames); }

ExprError error_of(const std::string& s, const std::vector<std::string>& names = kNames) {
  try {
    parse_expr(s, names);
  } catch (const ExprError& e) {
    return e;
  }
  FAIL("parsed but should not have: " << s);
  return ExprError(0, "");
}

TaskExpr random_expr(Rng& rng, int depth) {
  const auto pick = rng.below(depth <= 0 ? 3 : 7);
  switch (pick) {
    case 0: return TaskExpr::var(static_cast<int>(rng.below(3)));
    case 1: return rng.below(4) == 0 ? TaskExpr::top() : TaskExpr::var(static_cast<int>(rng.below(3)));
    case 2: return rng.below(4) == 0 ? TaskExpr::bottom() : TaskExpr::var(static_cast<int>(rng.below(3)));
    case 3: return TaskExpr::negate(random_expr(rng, depth - 1));
    case 4: return TaskExpr::binary(Op::And, random_expr(rng, depth - 1), random_expr(rng, depth - 1));
    case 5: return TaskExpr::binary(Op::Or, random_expr(rng, depth - 1), random_expr(rng, depth - 1));
    default: return TaskExpr::binary(Op::Xor, random_expr(rng, depth - 1), random_expr(rng, depth - 1));
  }
}

}  // namespace

TEST_CASE("every spelling of every operator") {
  for (auto s : {"L | T", "L || T", "L or T", "L ∨ T", "L∨T"}) CHECK(canon(s) == "L | T");
  for (auto s : {"L & T", "L && T", "L and T", "L ∧ T"}) CHECK(canon(s) == "L & T");
  for (auto s : {"!L", "~L", "not L", "¬L", "! L"}) CHECK(canon(s) == "!L");
  for (auto s : {"L ^ T", "L xor T", "L ⊻ T"}) CHECK(canon(s) == "L ^ T");
  for (auto s : {"1", "true", "top"}) CHECK(parse_expr(s, kNames).op == Op::Top);
  for (auto s : {"0", "false", "bottom"}) CHECK(parse_expr(s, kNames).op == Op::Bottom);
}

TEST_CASE("precedence: ! over & over ^ over |, left associative") {
  CHECK(canon("L | T & L") == "L | T & L");
  CHECK(parse_expr("L | T & L", kNames) == parse_expr("L | (T & L)", kNames));
  CHECK(parse_expr("L ^ T & L", kNames) == parse_expr("L ^ (T & L)", kNames));
  CHECK(parse_expr("L | T ^ L", kNames) == parse_expr("L | (T ^ L)", kNames));
  CHECK(parse_expr("!L & T", kNames) == parse_expr("(!L) & T", kNames));
  CHECK(parse_expr("L & T & L", kNames) == parse_expr("(L & T) & L", kNames));
  CHECK(canon("L & (T & L)") == "L & (T & L)");
  CHECK(canon("(L | T) & !(L & T)") == "(L | T) & !(L & T)");
  CHECK(canon("((((L))))") == "L");
  CHECK(canon("!!L") == "!!L");
  CHECK(canon("!(L ^ T) | 0") == "!(L ^ T) | 0");
}

TEST_CASE("unicode printing") {
  const auto e = parse_expr("(T | L) & !(T & L) ^ 1", kNames);
  CHECK(print_expr(e, kNames, Notation::Unicode) == "(T ∨ L) ∧ ¬(T ∧ L) ⊻ ⊤");
}

TEST_CASE("canonical printing parses back to the same tree (random expressions)") {
  Rng rng(42);
  std::vector<std::string> names{"A", "B_2", "long_name"};
  for (int i = 0; i < 2000; ++i) {
    const TaskExpr e = random_expr(rng, 5);
    const std::string text = print_expr(e, names);
    CAPTURE(text);
    CHECK(parse_expr(text, names) == e);
    CHECK(parse_expr(print_expr(e, names, Notation::Unicode), names) == e);
  }
}

TEST_CASE("a long expression prints as text the parser takes: no spaces once they would pass the limit") {
  const std::vector<std::string> names{"T", "L"};
  std::string chain = "T";
  while (chain.size() + 2 <= kMaxExprLength - 2) chain += chain.size() % 4 == 1 ? "|L" : "&T";
  const TaskExpr e = parse_expr(chain, names);
  const std::string printed = print_expr(e, names);
  CHECK(printed.size() <= kMaxExprLength);
  CHECK(printed == chain);  // the fewest parentheses, no spaces: the typed text itself
  CHECK(parse_expr(printed, names) == e);
  CHECK(print_expr(parse_expr("T|L&!T", names), names) == "T | L & !T");  // short ones keep their spaces
  CHECK(print_expr(parse_expr("T | (L & !T)", names), names, Notation::Compact) == "T|L&!T");
}

TEST_CASE("open parsing collects names in order") {
  std::vector<std::string> names;
  const auto e = parse_expr_open("Zed & alpha | Zed", names);
  CHECK(names == std::vector<std::string>{"Zed", "alpha"});
  CHECK(print_expr(e, names) == "Zed & alpha | Zed");
}

TEST_CASE("errors name the column and what was expected") {
  struct Case {
    std::string text;
    int column;
    std::string words;
  };
  const Case cases[] = {
      {"Q", 1, "unknown task 'Q' at column 1; known tasks: L, T"},
      {"L & Q", 5, "unknown task 'Q' at column 5"},
      {"", 1, "empty expression"},
      {"   ", 1, "empty expression"},
      {"L &", 4, "expected a task name, a constant or '(' at column 4, found the end"},
      {"(L | T", 7, "expected ')' at column 7 to close the '(' at column 1"},
      {"L | T)", 6, "unmatched ')' at column 6"},
      {"L T", 3, "expected an operator (| & ^) or the end of the expression at column 3, found 'T'"},
      {"L $ T", 3, "unexpected character '$' at column 3"},
      {"¬¬Q", 3, "unknown task 'Q' at column 3"},
      {"L ∨ ∧ T", 5, "expected a task name, a constant or '(' at column 5, found '∧'"},
      {"L | ()", 6, "found ')'"},
      {"L é", 3, "unexpected character 'é' at column 3"},
      {"10", 2, "found '0'"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const ExprError e = error_of(c.text);
    CHECK(e.column() == c.column);
    CHECK(std::string(e.what()).find(c.words) != std::string::npos);
  }
  CHECK(std::string(error_of("X", {}).what()).find("known tasks: none") != std::string::npos);
}

TEST_CASE("size measures") {
  const auto e = parse_expr("(L | T) & !(L & T)", kNames);
  CHECK(e.leaves() == 4);
  CHECK(e.operators() == 4);
}

TEST_CASE("nesting is bounded with a clear error; chains of any length cost no stack") {
  auto repeat = [](const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  };
  // 256 levels parse; the 257th is refused at its column (9,000 parentheses once overflowed the stack)
  CHECK(canon(repeat("(", kMaxExprNesting) + "L" + repeat(")", kMaxExprNesting)) == "L");
  const ExprError deep = error_of(repeat("(", 9000) + "L" + repeat(")", 9000));
  CHECK(deep.column() == kMaxExprNesting + 1);
  CHECK(std::string(deep.what()).find("nested too deeply at column 257") != std::string::npos);
  CHECK(std::string(error_of(repeat("!", 60'000) + "L").what()).find("nested too deeply") != std::string::npos);
  CHECK(std::string(error_of(repeat("!", 130'000) + "L").what()).find("expression too long: 130001 bytes, at most 65536") != std::string::npos);
  // a flat chain of 30,000 terms (once a stack overflow in evaluate and print) parses, prints
  // back to itself, evaluates and is released
  const TaskExpr e = parse_expr("L" + repeat("|T", 15'000) + repeat("&L", 14'999), kNames);
  CHECK(e.leaves() == 30'000);
  // (without spaces: with them it would be 120,001 bytes, more than the parser takes)
  CHECK(print_expr(e, kNames) == "L" + repeat("|T", 15'000) + repeat("&L", 14'999));
  CHECK(print_expr(e, kNames, Notation::Unicode).starts_with("L ∨ T ∨ T"));
  std::vector<GoalSet> bases(2, GoalSet(2));
  bases[0].insert(0);
  bases[1].insert(1);
  CHECK(evaluate(e, GoalSetAlgebra{2, &bases}) == GoalSet(2, true));
  // built by hand, far longer than the parser would take: evaluation, comparison, release
  const auto chain = [](int n, Op last) {
    TaskExpr t = TaskExpr::var(0);
    for (int i = 0; i < n; ++i) t = TaskExpr::binary(i + 1 == n ? last : i % 2 ? Op::Or : Op::Xor, std::move(t), TaskExpr::var(1));
    return t;
  };
  const TaskExpr built = chain(300'000, Op::Or);
  CHECK(built.operators() == 300'000);
  // compared with a second tree built apart: equal when every node is, unequal at the root's operator
  CHECK(built == chain(300'000, Op::Or));
  CHECK_FALSE(built == chain(300'000, Op::And));
  CHECK(evaluate(built, GoalSetAlgebra{2, &bases}) == GoalSet(2, true));  // ... ^ T | T: both goals
}
