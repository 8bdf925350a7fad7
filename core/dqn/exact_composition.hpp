#pragma once
// The ceiling of zero-shot composition in the relaxed game: the oracle's exact EVFs of the tasks a
// network set learned (and of SUP), under the networks' value rewards, composed by the same algebra
// the networks' values go through (NetworkSet::predicates_of, compose_values) and played by GPI.
// The relaxed game breaks the algebra's assumption that every task shares one absorbing set (thesis
// 5.5.2: a task's undesired objects are collected in passing, SUP's episodes end at every object),
// so exact values composed need not be optimal; what this policy misses, no learning recovers.
#include "dqn/dqn_eval.hpp"
#include "dqn/network_set.hpp"

namespace ta::dqn {

// Refuses a set whose values are undiscounted (unreachable goals would be -inf there) or not of
// the relaxed game. The set must outlive the policy.
BatchPolicy exact_composed_policy(const NetworkSet& set, const TaskExpr& expr);

}  // namespace ta::dqn
