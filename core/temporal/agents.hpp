#pragma once
// Two ways to act on a temporal task from EVFs alone, with no learning (beyond the thesis, its
// section 6.1):
//   planner        plans over (automaton state, goal): ending at goal g from state s is worth what
//                  the upper bound's EVF V̄_SUP(s, g) says, followed by the value of the automaton
//                  state g's event leads to, from g; it acts greedily on Q̄_SUP towards the goal it
//                  chose. With exact EVFs on a deterministic map this is the optimum.
//   skill machine  the authors' later method: value iteration over the automaton alone (discount
//                  0.9) picks, per state, the transition to aim for; the skill there is the Boolean
//                  composition of the base EVFs for the goals that take it (its minimal
//                  expression), followed greedily (GPI over the goals that take the transition)
//                  until the next event.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "algebra/task_lattice.hpp"
#include "evf/evf.hpp"
#include "temporal/product.hpp"

namespace ta {

// What the agents act from: the upper bound's EVF, the rewards its values are in (a network's
// may differ from the task's: another γ or r̄_MIN), and any Boolean task's EVF as the base EVFs
// compose it (the homomorphism: tables, networks or the oracle's, thesis Theorem 4.3.2).
struct EvfSource {
  Evf sup;
  RewardSpec values;
  std::function<Evf(const TaskExpr&)> compose;
};

// The moves k a value V̄_SUP(s, g) stands for under the rewards it is in,
// V = Σ_{t<k} γ^t r_step + γ^k r_U (a network's γ may differ from the task's).
double moves_to_reach(double v, const RewardSpec& values);

// An action for every (state, automaton state), at ProductTask::index.
std::vector<int> planner_policy(const ProductTask& task, const Evf& sup, const RewardSpec& values);

// The machine's choice, from the automaton alone: per state the state it aims for (itself when
// terminal) and the composed task of the goals that take it there (none when terminal).
struct SkillChoice {
  std::vector<std::size_t> aim;
  std::vector<std::optional<TaskExpr>> skill;
};
SkillChoice skill_choice(const Automaton& a, const TaskLattice& lattice);

struct SkillMachine {
  std::vector<int> action;  // at ProductTask::index
  SkillChoice choice;
};
SkillMachine skill_machine(const ProductTask& task, const TaskLattice& lattice, const std::function<Evf(const TaskExpr&)>& compose);

}  // namespace ta
