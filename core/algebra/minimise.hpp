#pragma once
// Minimal expressions for a Boolean function of k base tasks, given on the codes that occur
// (a goal's code has bit j set when base task j contains it); codes that no goal has are
// don't-cares. Cost: fewest base-task occurrences, then fewest operators.
//   k <= 3: exact minimum formula over ! & | ^ (dynamic programming over truth tables).
//   k <= 8: exact two-level minimum (Quine-McCluskey, exact cover by branch and bound) of the
//           function or of its complement, whichever is smaller.
//   larger: a greedy two-level cover (flagged as not exact).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "algebra/task_expr.hpp"

namespace ta {

struct MinimalExpr {
  TaskExpr expr;
  std::string method;  // "formula", "two-level" or "greedy"
  bool exact = true;
};

// Goal classes a minimal expression covers on each side at most (the width of the cover solver's bitsets).
inline constexpr std::size_t kMaxCoverCodes = 1024;

MinimalExpr minimal_expression(int k, const std::vector<std::uint32_t>& on_codes, const std::vector<std::uint32_t>& off_codes);

}  // namespace ta
