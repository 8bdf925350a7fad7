#pragma once
// A temporal formula compiled to a deterministic automaton over a domain's goals: a state is what
// the events so far leave to satisfy (the formula progressed through them), the states that
// behave alike merged (Moore's refinement). An episode starts in `initial`, moves at every event,
// ends with success on entering an accepting state (the events so far, as a finished trace,
// satisfy the formula) and with failure on entering a rejecting one (no continuation can).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/goal_set.hpp"
#include "temporal/formula.hpp"

namespace ta {

// The automaton's size bound (its states after merging), and the formulas explored before it.
inline constexpr std::size_t kMaxAutomatonStates = 256;
inline constexpr std::size_t kMaxProgressedFormulas = 4'096;

// A formula refused for what it means on this domain (it parses): satisfied before any event,
// satisfied by no sequence of the domain's goals, or an automaton over the bound.
class TemporalTaskError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Automaton {
  std::size_t states = 0, goals = 0;
  std::size_t initial = 0;
  std::vector<bool> accepting, rejecting;
  std::vector<std::uint32_t> next;  // [state * goals + goal]

  std::size_t step(std::size_t state, std::size_t goal) const { return next[state * goals + goal]; }
  bool terminal(std::size_t state) const { return accepting[state] || rejecting[state]; }
  // The goals whose event takes `from` to `to`.
  GoalSet goals_between(std::size_t from, std::size_t to) const;
};

// base_goals[i]: the goals base task i desires (an event at goal g satisfies task i when g is in
// it). Throws TemporalTaskError for a refused formula.
Automaton compile_automaton(const Formula& f, const std::vector<GoalSet>& base_goals, std::size_t goals);

}  // namespace ta
