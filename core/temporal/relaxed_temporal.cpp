#include "temporal/relaxed_temporal.hpp"

#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <set>

#include "dqn/network_algebra.hpp"
#include "evf/rollouts.hpp"
#include "game/game_env.hpp"
#include "game/game_oracle.hpp"
#include "game/objects.hpp"
#include "temporal/game_temporal.hpp"

namespace ta {
namespace {

constexpr std::size_t kMoves = 4;
using game::ObjectMask;

unsigned mask_bits(const ObjectMask& m) {
  unsigned b = 0;
  for (std::size_t o = 0; o < game::kObjects; ++o) b |= static_cast<unsigned>(m[o]) << o;
  return b;
}

int best_move(const double* q) {
  int arg = 0;
  for (int a = 1; a < static_cast<int>(kMoves); ++a)
    if (q[a] > q[arg] + kTieTolerance * std::max(1.0, std::abs(q[arg]))) arg = a;
  return arg;
}

// The planner of one episode: each goal valued by V̄_SUP of the board it is seen from, followed by
// the value of where its event leads; only events that move the automaton are aimed for
// (collecting an object that leaves it where it is gains nothing).
class RelaxedPlanner {
 public:
  RelaxedPlanner(const Automaton& a, const BoardValueSource& values) : a_(a), values_(values), rewards_(game::reward_spec_of(game::Setting::Relaxed)) {}

  // The goal to aim for from this board in automaton state q, and its value (-1e9: none).
  std::pair<int, double> best(const game::Layout& l, const ObjectMask& present, std::size_t q) {
    const std::vector<double>& sup = board(l, present);
    int arg = -1;
    double top = -1e9;
    for (std::size_t g = 0; g < game::kObjects; ++g) {
      const std::size_t q2 = a_.step(q, g);
      if (!present[g] || q2 == q) continue;
      double reach = -INFINITY;
      for (std::size_t m = 0; m < kMoves; ++m) reach = std::max(reach, sup[g * kMoves + m]);
      const double end = a_.accepting[q2] ? rewards_.r_full : a_.rejecting[q2] ? rewards_.r_empty : rewards_.step_reward + after(l, present, g, q2);
      const double v = moves_to_reach(reach, values_.values) * rewards_.step_reward + end;
      if (v > top + kTieTolerance * std::max(1.0, std::abs(top))) top = v, arg = static_cast<int>(g);
    }
    return {arg, top};
  }
  const std::vector<double>& board(const game::Layout& l, const ObjectMask& present) {
    const auto key = std::make_pair(l.player.row * game::kBoardSize + l.player.col, mask_bits(present));
    auto it = boards_.find(key);
    if (it == boards_.end()) it = boards_.emplace(key, values_.q(l, present, TaskExpr::top())).first;
    return it->second;
  }

 private:
  // W(q, objects left, standing on goal g's cell), memoised.
  double after(const game::Layout& l, ObjectMask present, std::size_t g, std::size_t q) {
    present[g] = false;
    const auto key = std::make_tuple(q, mask_bits(present), g);
    if (const auto it = after_.find(key); it != after_.end()) return it->second;
    game::Layout there = l;
    there.player = l.objects[g];
    return after_[key] = best(there, present, q).second;
  }

  const Automaton& a_;
  const BoardValueSource& values_;
  RewardSpec rewards_;
  std::map<std::pair<int, unsigned>, std::vector<double>> boards_;
  std::map<std::tuple<std::size_t, unsigned, std::size_t>, double> after_;
};

}  // namespace

BoardValueSource network_board_values(dqn::NetworkSet& set) {
  auto inputs = std::make_shared<const dqn::GameInputs>(set.image_size());
  return {[&set, inputs](const game::Layout& l, const ObjectMask& present, const TaskExpr& e) {
            const std::vector<float> q = dqn::compose_values(e, set.predicate_values(dqn::board_queries(game::Setting::Relaxed, l, present, *inputs)));
            return std::vector<double>(q.begin(), q.end());
          },
          set.value_spec()};
}

BoardValueSource exact_board_values() {
  const RewardSpec spec = game::reward_spec_of(game::Setting::Relaxed);
  return {[spec](const game::Layout& l, const ObjectMask& present, const TaskExpr& e) {
            const std::vector<double> all = game::relaxed_evf(l, present, game::desired_objects(e), spec);
            const auto p = static_cast<std::size_t>(l.player.row * game::kBoardSize + l.player.col);
            return std::vector<double>(all.begin() + static_cast<long>(p * game::kObjects * kMoves), all.begin() + static_cast<long>((p + 1) * game::kObjects * kMoves));
          },
          spec};
}

std::optional<RelaxedOptimum> relaxed_temporal_optimum(const game::Layout& layout, const Automaton& a, const RewardSpec& r) {
  // breadth first over (cell, objects left, automaton state): the first success and the first
  // failure found are the shortest of each
  struct Node {
    Cell player;
    ObjectMask present;
    std::size_t q;
    int moves;
  };
  std::vector<bool> seen(static_cast<std::size_t>(game::kBoardSize * game::kBoardSize) * 64 * a.states, false);
  auto id = [&a](const Node& n) { return (static_cast<std::size_t>(n.player.row * game::kBoardSize + n.player.col) * 64 + mask_bits(n.present)) * a.states + n.q; };
  ObjectMask all;
  all.fill(true);
  std::deque<Node> queue{{layout.player, all, a.initial, 0}};
  seen[id(queue.front())] = true;
  std::optional<int> success, failure;
  while (!queue.empty() && !(success && failure)) {
    const Node n = queue.front();
    queue.pop_front();
    for (int m = 0; m < static_cast<int>(kMoves); ++m) {
      game::Layout l = layout;
      l.player = n.player;
      Node next{{}, n.present, n.q, n.moves + 1};
      const int o = game::relaxed_move(l, next.present, m);
      next.player = l.player;
      if (o >= 0) next.q = a.step(n.q, static_cast<std::size_t>(o));
      if (o >= 0 && a.accepting[next.q]) success = success.value_or(next.moves);
      else if (o >= 0 && a.rejecting[next.q]) failure = failure.value_or(next.moves);
      else if (!seen[id(next)]) seen[id(next)] = true, queue.push_back(next);
    }
  }
  if (!success && !failure) return std::nullopt;
  const double win = success ? (*success - 1) * r.step_reward + r.r_full : -INFINITY;
  const double lose = failure ? (*failure - 1) * r.step_reward + r.r_empty : -INFINITY;
  return RelaxedOptimum{std::max(win, lose), win >= lose};
}

RelaxedEpisode play_relaxed(const game::Layout& layout, const Automaton& a, const BaseTasks& bases, const BoardValueSource& values, TemporalAgent agent,
                            int step_limit) {
  const RewardSpec r = game::reward_spec_of(game::Setting::Relaxed);
  RelaxedPlanner planner(a, values);
  const SkillChoice skills = agent == TemporalAgent::SkillMachine ? skill_choice(a, TaskLattice(game::kObjects, bases)) : SkillChoice{};
  RelaxedEpisode e;
  game::Layout l = layout;
  ObjectMask present;
  present.fill(true);
  std::size_t q = a.initial;
  std::set<std::tuple<int, unsigned, std::size_t>> visited;  // (cell, objects left, automaton state)
  auto record = [&] {
    visited.insert({l.player.row * game::kBoardSize + l.player.col, mask_bits(present), q});
    e.cells.push_back(l.player);
    e.automaton.push_back(q);
    e.present.push_back(present);
  };
  record();
  for (int step = 0; step < step_limit && !e.success && !e.failure; ++step) {
    int move = 0;
    if (agent == TemporalAgent::Planner) {
      // greedy on Q̄_SUP towards the chosen goal, with what the planner knows of the board (it
      // must, to plan over the objects left): never onto an object whose event fails the task,
      // never into a wall, and never back to a state of this episode (a shortest way repeats
      // none, so this only breaks the loops a network's errors can make)
      const int g = planner.best(l, present, q).first;
      if (g >= 0) {
        const std::vector<double>& sup = planner.board(l, present);
        double toward[kMoves];
        for (std::size_t m = 0; m < kMoves; ++m) {
          game::Layout next = l;
          ObjectMask left = present;
          const int o = game::relaxed_move(next, left, static_cast<int>(m));
          const std::size_t q2 = o >= 0 ? a.step(q, static_cast<std::size_t>(o)) : q;
          const bool fails = o >= 0 && a.rejecting[q2], still = next.player == l.player;
          const bool again = visited.contains({next.player.row * game::kBoardSize + next.player.col, mask_bits(left), q2});
          toward[m] = sup[static_cast<std::size_t>(g) * kMoves + m] - (fails ? 1e9 : 0.0) - (still ? 1e6 : 0.0) - (again ? 1e3 : 0.0);
        }
        move = best_move(toward);
      }
    } else {
      // GPI over the goals of the aimed transition still on the board
      const std::vector<double> skill = values.q(l, present, *skills.skill[q]);
      double top[kMoves];
      for (std::size_t m = 0; m < kMoves; ++m) top[m] = -INFINITY;
      for (std::size_t g : a.goals_between(q, skills.aim[q]).members())
        if (present[g])
          for (std::size_t m = 0; m < kMoves; ++m) top[m] = std::max(top[m], skill[g * kMoves + m]);
      move = best_move(top);
    }
    const int o = game::relaxed_move(l, present, move);
    if (o >= 0) q = a.step(q, static_cast<std::size_t>(o));
    e.success = o >= 0 && a.accepting[q];
    e.failure = o >= 0 && a.rejecting[q];
    e.ret += e.success ? r.r_full : e.failure ? r.r_empty : r.step_reward;
    record();
  }
  return e;
}

TemporalReport judge_relaxed_temporal(const std::string& formula, const BoardValueSource& values, const std::vector<TemporalAgent>& agents, std::size_t layouts,
                                      std::uint64_t seed, const std::function<void(std::size_t, std::size_t)>& progress) {
  TemporalReport r;
  r.automaton = compile_game_automaton(formula);
  const BaseTasks bases{game::predicate_names(), game::predicate_goals()};
  const RewardSpec rewards = game::reward_spec_of(game::Setting::Relaxed);
  std::vector<AgentScore> scores(agents.size() + 1);
  scores[0].agent = "oracle";
  for (std::size_t i = 0; i < agents.size(); ++i) scores[i + 1].agent = agent_name(agents[i]);
  Rng rng(seed);
  for (std::size_t k = 0; k < layouts; ++k) {
    const game::Layout layout = game::random_layout(rng);
    if (progress) progress(k + 1, layouts);
    const std::optional<RelaxedOptimum> best = relaxed_temporal_optimum(layout, r.automaton, rewards);
    if (!best) continue;  // no ending within reach on this layout: nothing to judge
    for (std::size_t i = 0; i < scores.size(); ++i) {
      AgentScore& s = scores[i];
      double ret = best->value;
      bool success = best->success;
      if (i > 0) {
        const RelaxedEpisode e = play_relaxed(layout, r.automaton, bases, values, agents[i - 1]);
        ret = e.ret;
        success = e.success;
      }
      s.returns.push_back(ret);
      ++s.starts;
      s.optimal_starts += is_optimal_return(ret, best->value);
      s.success_starts += success;
      s.mean_return += ret;
      s.optimal_mean_return += best->value;
    }
  }
  for (AgentScore& s : scores) {
    const double n = static_cast<double>(std::max<std::size_t>(1, s.starts));
    s.mean_return /= n;
    s.optimal_mean_return /= n;
    s.mean_return_gap = s.optimal_mean_return - s.mean_return;
  }
  r.scores = std::move(scores);
  if (std::find(agents.begin(), agents.end(), TemporalAgent::SkillMachine) != agents.end()) r.skills = skill_choice(r.automaton, TaskLattice(game::kObjects, bases)).skill;
  return r;
}

}  // namespace ta
