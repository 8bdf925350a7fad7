#pragma once
// Q̄_INF from Q̄_SUP, one value at a time, for tables and networks alike (thesis 5.2: NOT needs
// both bounds, and learning Q̄_SUP alone suffices). The two tasks share every path and differ only
// in the goal's reward at its end, r_U against r_∅. With a step reward r and discount γ < 1 a path
// of T steps is worth Q̄_SUP = -c + γ^T (r_U + c), c = -r / (1 - γ), so
// Q̄_INF = Q̄_SUP - (r_U - r_∅) (Q̄_SUP + c) / (r_U + c); γ = 1 gives Q̄_SUP - (r_U - r_∅). Where an
// action ends at another goal both are r̄_MIN: the caller knows where, and does not ask.
#include "problem/task.hpp"

namespace ta {

inline double inf_value_from_sup(double sup, const RewardSpec& r) {
  const double spread = r.r_full - r.r_empty;
  if (r.gamma >= 1.0) return sup - spread;
  const double c = -r.step_reward / (1.0 - r.gamma);
  return sup - spread * (sup + c) / (r.r_full + c);
}

}  // namespace ta
