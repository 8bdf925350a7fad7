#pragma once
// The base networks of one setting (e.g. Blue, Purple, Square and SUP) as a whole that answers for
// every predicate name: a predicate with its own network reads it, any other is composed from the
// learned ones by its minimal expression (Beige = !Blue & !Purple), so every expression over
// Blue, Purple, Beige, Square and Circle evaluates with no further learning (thesis 5.4).
#include <optional>
#include <string>
#include <vector>

#include "dqn/network_algebra.hpp"
#include "algebra/task_lattice.hpp"

namespace ta::dqn {

struct NamedNetwork {
  std::string task;  // the expression it learned, over the predicate names; "1" is SUP
  nn::Network<float> network;
  std::vector<bool> goals = std::vector<bool>(game::kObjects, true);  // its goal buffer (GoalNetwork)
};

// Why a network trained on `task` cannot join a set ("" when it can: one object predicate, or SUP).
// Composition reads each predicate from the set's networks; a network of an expression such as
// Blue | Square separates no predicate from the others, so the set could not name what it generates.
std::string network_task_problem(const std::string& task);

class NetworkSet {
 public:
  // Needs one SUP network and at least one other; every network's outputs must be the setting's
  // actions. `values`: the rewards the values are in (they must agree across the networks; a
  // network without every goal needs rewards where unreached_goal_value is known).
  NetworkSet(game::Setting setting, std::vector<NamedNetwork> networks, RewardSpec values);
  game::Setting setting() const { return setting_; }
  const RewardSpec& value_spec() const { return values_; }
  int image_size() const { return image_size_; }
  std::vector<std::string> learned_tasks() const;  // the base networks' tasks, in order

  // An expression over the predicate names, checked: an error names a predicate that the learned
  // networks cannot make (goal pairs no network separates).
  TaskExpr parse(const std::string& text) const;
  GoalSet goals_of(const TaskExpr& expr) const;
  // Every task the learned networks generate (all 64 when they separate the six objects), as
  // minimal expressions over the learned tasks' names, bottom first.
  std::vector<std::string> generated_tasks() const;

  // The predicates' values on a batch (NetworkValues over the predicate names), each network run
  // once; a predicate that cannot be made is left empty (parse refuses expressions using it).
  NetworkValues predicate_values(const QueryBatch& batch);
  // The predicates' values from values of the learned tasks (in learned_tasks() order, with SUP's
  // and INF's): what predicate_values does after the networks have run, for other sources of the
  // learned tasks' values (the oracle's, in exact_composition.hpp).
  NetworkValues predicates_of(const NetworkValues& learned) const;

 private:
  game::Setting setting_;
  std::optional<NamedNetwork> sup_;  // before nets_: nets_'s initialiser sets it
  std::vector<NamedNetwork> nets_;   // the base networks; SUP apart
  RewardSpec values_;
  int image_size_ = 0;
  TaskLattice lattice_;                            // the learned networks' goal sets
  std::vector<std::optional<TaskExpr>> made_of_;   // per predicate: its expression over nets_
};

}  // namespace ta::dqn
