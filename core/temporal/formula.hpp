#pragma once
// Temporal tasks, the step thesis section 6.1 leaves ("collect blue squares then circles but never
// beige ones"): formulas of linear temporal logic over finite traces of events. An event is the
// end of a base task at a goal (STAY on a goal cell, PICKUP on an object); a Boolean expression of
// today's language over the base-task names holds of an event when it desires the event's goal.
//   next A      X A      the next event satisfies A
//   eventually A  F A    some event from here on satisfies A
//   always A    G A      every event from here on satisfies A (none left: it holds)
//   A until B   A U B    B at some event, A at every one before it
//   A then B             eventually A, and after that event eventually B (A then B then C chains)
//   never A              always not A
// with the Boolean operators (| & ^ !) over formulas too. Precedence, loosest first: then, |, ^, &,
// until, then the prefix operators; then and until group to the right. The words are operators on
// every map; a letter X F G U is the task of that name when the map has one.
#include <memory>
#include <string>
#include <vector>

#include "algebra/task_expr.hpp"

namespace ta {

enum class TemporalOp { Atom, Not, And, Or, Next, Eventually, Always, Until };

struct Formula {
  TemporalOp op = TemporalOp::Atom;
  TaskExpr atom;  // Atom: a Boolean expression over the base tasks
  std::shared_ptr<const Formula> lhs, rhs;  // rhs for And, Or, Until

  static Formula of(TaskExpr e);
  static Formula unary(TemporalOp op, Formula a);
  static Formula binary(TemporalOp op, Formula a, Formula b);
};

// Parses over the base-task names; throws ExprError naming the column (unknown names, a missing
// operand, nesting beyond kMaxExprNesting, length beyond kMaxExprLength).
Formula parse_formula(const std::string& text, const std::vector<std::string>& names);
// Whether the formula has a temporal operator (else it is a Boolean task: its first event decides).
bool is_temporal(const Formula& f);
// The formula with X F G U and the Boolean operators (then and never as they desugar).
std::string print_formula(const Formula& f, const std::vector<std::string>& names, Notation n = Notation::Ascii);

}  // namespace ta
