// The expression parser: any input parses or is refused with ExprError; what parses prints back
// to text that parses to the same tree, and evaluates.
#include <cstdint>
#include <string>

#include "algebra/algebra.hpp"
#include "algebra/task_expr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> names;
  ta::TaskExpr e;
  try {
    e = ta::parse_expr_open(text, names);
  } catch (const ta::ExprError&) {
    return 0;
  }
  const std::string printed = ta::print_expr(e, names);
  if (printed.size() <= ta::kMaxExprLength && !(ta::parse_expr(printed, names) == e)) __builtin_trap();
  ta::print_expr(e, names, ta::Notation::Unicode);
  std::vector<ta::GoalSet> bases(names.size(), ta::GoalSet(3));
  for (std::size_t i = 0; i < bases.size(); ++i) bases[i].insert(i % 3);
  ta::evaluate(e, ta::GoalSetAlgebra{3, &bases});
  return 0;
}
