#include "dqn/network_set.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include "game/objects.hpp"

namespace ta::dqn {
namespace {

BaseTasks learned_bases(const std::vector<NamedNetwork>& nets) {
  BaseTasks b;
  for (const NamedNetwork& n : nets) {
    if (const std::string why = network_task_problem(n.task); !why.empty()) throw std::invalid_argument(why);
    b.names.push_back(n.task);
    b.sets.push_back(game::desired_objects(game::parse_game_task(n.task)));
  }
  return b;
}

bool uses_base(const TaskExpr& e, int base) {
  return e.any_node([base](const TaskExpr& n) { return n.op == Op::Base && n.base == base; });
}

std::vector<NamedNetwork> without_sup(std::vector<NamedNetwork>& all, std::optional<NamedNetwork>& sup) {
  std::vector<NamedNetwork> rest;
  for (NamedNetwork& n : all) {
    if (n.task == "1" || n.task == "SUP") {
      if (sup) throw std::invalid_argument("two SUP networks");
      sup.emplace(std::move(n));
    } else {
      rest.push_back(std::move(n));
    }
  }
  if (!sup) throw std::invalid_argument("no SUP network: Q̄_SUP (and from it Q̄_INF) bound every composition");
  if (rest.empty()) throw std::invalid_argument("no base network besides SUP");
  return rest;
}

}  // namespace

std::string network_task_problem(const std::string& task) {
  const auto& names = game::predicate_names();
  if (task == "1" || task == "SUP" || std::find(names.begin(), names.end(), task) != names.end()) return "";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return "a network of the expression '" + task + "' cannot be composed with others: composition reads each object predicate (" + list +
         ") from networks of single predicates; train those (each alone) and compose " + task + " from them";
}

NetworkSet::NetworkSet(game::Setting setting, std::vector<NamedNetwork> networks, RewardSpec values)
    : setting_(setting), nets_(without_sup(networks, sup_)), values_(values), lattice_(game::kObjects, learned_bases(nets_)) {
  const int actions = static_cast<int>(game::action_count(setting));
  image_size_ = sup_->network.architecture().input.at(1);
  auto check = [&](const NamedNetwork& n) {
    if (n.network.outputs() != actions) throw std::invalid_argument("network '" + n.task + "' has " + std::to_string(n.network.outputs()) + " outputs; the setting has " + std::to_string(actions) + " actions");
    if (n.network.architecture().input.at(1) != image_size_) throw std::invalid_argument("network '" + n.task + "' takes pictures of another size than SUP's");
    for (std::size_t o = 0; o < game::kObjects; ++o)
      if (!n.goals.at(o) && !unreached_goal_value(values_))
        throw std::invalid_argument("network '" + n.task + "' was not trained on the goal " + game::object_name(o) +
                                    ", and under its rewards (wrong-goal reward other than step / (1 - gamma)) its value there is unknown; train it with --goals all");
  };
  check(*sup_);
  for (const NamedNetwork& n : nets_) check(n);
  for (const GoalSet& p : game::predicate_goals()) {
    const Expressibility e = lattice_.express(p);
    made_of_.push_back(e.expressible ? std::optional<TaskExpr>(e.expression->expr) : std::nullopt);
  }
}

std::vector<std::string> NetworkSet::learned_tasks() const {
  std::vector<std::string> out;
  for (const NamedNetwork& n : nets_) out.push_back(n.task);
  return out;
}

TaskExpr NetworkSet::parse(const std::string& text) const {
  const TaskExpr e = game::parse_game_task(text);
  const auto& names = game::predicate_names();
  for (std::size_t p = 0; p < names.size(); ++p)
    if (!made_of_[p] && uses_base(e, static_cast<int>(p))) {
      std::string learned;
      for (const NamedNetwork& n : nets_) learned += (learned.empty() ? "" : ", ") + n.task;
      throw std::invalid_argument(names[p] + " cannot be composed from the networks of " + learned + " (they do not separate its objects from the others)");
    }
  return e;
}

std::vector<std::string> NetworkSet::generated_tasks() const {
  std::vector<std::string> names;
  for (const std::string& n : lattice_.bases().names)  // a learned expression reads as one operand
    names.push_back(std::all_of(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); }) ? n : "(" + n + ")");
  std::vector<std::string> out;
  for (const GeneratedTask& t : lattice_.enumerate()) out.push_back(print_expr(t.expression.expr, names));
  return out;
}

GoalSet NetworkSet::goals_of(const TaskExpr& expr) const { return game::desired_objects(expr); }

NetworkValues NetworkSet::predicate_values(const QueryBatch& batch) {
  BaseNetworks learned;
  for (NamedNetwork& n : nets_) learned.bases.push_back({&n.network, n.goals});
  learned.sup = {&sup_->network, sup_->goals};
  learned.rewards = values_;
  return predicates_of(network_values(learned, batch));
}

NetworkValues NetworkSet::predicates_of(const NetworkValues& learned) const {
  NetworkValues out{{}, learned.sup, learned.inf, learned.actions};
  for (const auto& m : made_of_) out.bases.push_back(m ? compose_values(*m, learned) : std::vector<float>{});
  return out;
}

}  // namespace ta::dqn
