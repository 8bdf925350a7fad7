#include "algebra/task_lattice.hpp"

#include <algorithm>
#include <bit>
#include <set>
#include <stdexcept>

#include "support/rng.hpp"

namespace ta {

BaseTasks generators_from_well_order(std::size_t n, const std::string& prefix) {
  BaseTasks b;
  std::size_t k = 0;
  while ((std::size_t{1} << k) < n) ++k;
  for (std::size_t j = 0; j < k; ++j) {
    GoalSet s(n);
    for (std::size_t g = 0; g < n; ++g)
      if (g >> (k - 1 - j) & 1U) s.insert(g);
    b.names.push_back(prefix + std::to_string(j));
    b.sets.push_back(std::move(s));
  }
  return b;
}

BaseTasks named_boolean_tasks(const GridMap& map) {
  BaseTasks b;
  for (const auto& t : map.tasks) {
    if (t.dense) continue;
    GoalSet s(map.goals.size());
    for (std::size_t g = 0; g < t.levels.size(); ++g)
      if (t.levels[g] == 1.0) s.insert(g);
    b.names.push_back(t.name);
    b.sets.push_back(std::move(s));
  }
  return b;
}

TaskLattice::TaskLattice(std::size_t goal_count, BaseTasks bases)
    : goal_count_(goal_count), bases_(std::move(bases)), codes_(goal_count, 0) {
  if (bases_.sets.size() > kMaxBaseTasks)
    throw std::invalid_argument(std::to_string(bases_.sets.size()) + " base tasks: at most " + std::to_string(kMaxBaseTasks) + " are supported (the goals' codes are 32-bit)");
  if (bases_.names.size() != bases_.sets.size()) throw std::invalid_argument("base task names and sets differ in number");
  for (std::size_t j = 0; j < bases_.sets.size(); ++j) {
    if (bases_.sets[j].universe() != goal_count) throw std::invalid_argument("base task '" + bases_.names[j] + "' has the wrong goal count");
    for (std::size_t g = 0; g < goal_count; ++g)
      if (bases_.sets[j].contains(g)) codes_[g] |= 1U << j;
  }
  classes_ = codes_;
  std::sort(classes_.begin(), classes_.end(), std::greater<>());
  classes_.erase(std::unique(classes_.begin(), classes_.end()), classes_.end());
  for (auto c : classes_) {
    GoalSet s(goal_count);
    for (std::size_t g = 0; g < goal_count; ++g)
      if (codes_[g] == c) s.insert(g);
    class_goals_.push_back(std::move(s));
  }
}

Expressibility TaskLattice::express(const GoalSet& desired) const {
  Expressibility out;
  if (desired.universe() != goal_count_) throw std::invalid_argument("goal set over the wrong number of goals");
  std::vector<std::uint32_t> on, off;
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const GoalSet in = class_goals_[c] & desired;
    if (in.empty()) {
      off.push_back(classes_[c]);
    } else if (in == class_goals_[c]) {
      on.push_back(classes_[c]);
    } else {
      const auto yes = in.members();
      const auto no = (class_goals_[c] & desired.complement()).members();
      for (auto y : yes)
        for (auto n : no) out.inseparable.emplace_back(y, n);
    }
  }
  if (!out.inseparable.empty()) return out;
  out.expressible = true;
  out.expression = minimal_expression(k(), on, off);
  return out;
}

std::vector<GeneratedTask> TaskLattice::enumerate(std::size_t max_log2) const {
  const std::size_t m = classes_.size();
  if (m > max_log2 || m > 30)
    throw std::invalid_argument("these base tasks generate 2^" + std::to_string(m) + " tasks, more than the 2^" + std::to_string(max_log2) + " that can be listed");
  std::vector<GeneratedTask> out;
  out.reserve(std::size_t{1} << m);
  for (std::uint32_t mask = 0; mask < (1U << m); ++mask) {
    GoalSet goals(goal_count_);
    std::vector<std::uint32_t> on, off;
    for (std::size_t c = 0; c < m; ++c) {
      if (mask >> c & 1U) {
        goals = goals | class_goals_[c];
        on.push_back(classes_[c]);
      } else {
        off.push_back(classes_[c]);
      }
    }
    out.push_back({std::move(goals), minimal_expression(k(), on, off)});
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> TaskLattice::covers(const std::vector<GeneratedTask>& tasks) const {
  // enumerate() indexes tasks by class mask, so covers differ in exactly one mask bit
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  const std::size_t m = classes_.size();
  if (tasks.size() != (std::size_t{1} << m)) throw std::invalid_argument("covers() needs the full enumeration");
  for (std::size_t lower = 0; lower < tasks.size(); ++lower)
    for (std::size_t c = 0; c < m; ++c)
      if (!(lower >> c & 1U)) edges.emplace_back(lower, lower | (std::size_t{1} << c));
  return edges;
}

MapGenerators map_generators(const GridMap& map) {
  const std::size_t n = map.goals.size();
  BaseTasks named = named_boolean_tasks(map);
  // more than 31 named tasks: the Boolean-table generators (ceil(log2 |G|) of them) instead
  const bool usable = !named.sets.empty() && named.sets.size() <= kMaxBaseTasks;
  if (!usable) return {TaskLattice(n, generators_from_well_order(n)), false};
  TaskLattice lattice(n, std::move(named));
  if (lattice.separates_all_goals()) return {std::move(lattice), true};
  return {TaskLattice(n, generators_from_well_order(n)), false};
}

std::vector<GoalSet> goal_sets_to_check(const TaskLattice& lattice, std::uint64_t seed, std::size_t sample,
                                        std::size_t exhaustive_goals) {
  const std::size_t n = lattice.goal_count();
  std::vector<GoalSet> out;
  // a sample as large as the 2^|G| goal sets (less the ones listed first) is all of them
  const bool all = n <= exhaustive_goals || (n < 20 && sample + 2 + lattice.bases().sets.size() >= (std::size_t{1} << n));
  if (all) {
    for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << n); ++mask) {
      GoalSet s(n);
      for (std::size_t g = 0; g < n; ++g)
        if (mask >> g & 1U) s.insert(g);
      out.push_back(std::move(s));
    }
    return out;
  }
  std::set<GoalSet> chosen;
  for (GoalSet s : {GoalSet(n, false), GoalSet(n, true)})
    if (chosen.insert(s).second) out.push_back(std::move(s));
  for (const auto& s : lattice.bases().sets)
    if (chosen.insert(s).second) out.push_back(s);
  Rng rng(seed);
  const std::size_t wanted = out.size() + sample;
  while (out.size() < wanted) {
    GoalSet s(n);
    for (std::size_t g = 0; g < n; ++g)
      if (rng.below(2)) s.insert(g);
    if (chosen.insert(s).second) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ta
