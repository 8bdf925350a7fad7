#include "learn/model_learner.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace ta {

ModelBasedExtendedLearner::ModelBasedExtendedLearner(const TaskFamily& family, std::vector<Task> tasks, LearnerOptions opt,
                                                     std::vector<const std::vector<double>*> targets)
    : family_(&family), tasks_(std::move(tasks)), opt_(opt),
      env_(family, tasks_.empty() ? Task{} : tasks_[0], opt.episode_step_limit),
      model_(family.states() * kActions), known_goal_(family.goals(), false) {
  if (tasks_.empty()) throw std::invalid_argument("the model learner needs at least one task");
  if (!family.deterministic()) throw std::invalid_argument("the model learner needs deterministic dynamics (slip 0)");
  for (const auto& t : tasks_)
    if (!t.stops.empty()) throw std::invalid_argument("the model learner needs the shared absorbing set");
  if (targets.empty() && opt_.target) targets.push_back(opt_.target);
  if (!targets.empty() && targets.size() != tasks_.size()) throw std::invalid_argument("one convergence target per task");
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    q_.emplace_back(family.states(), family.goals());
    trackers_.emplace_back(q_.back().q, targets.empty() ? nullptr : targets[t], opt_.tolerance);
  }
  state_ = env_.reset(opt_.seed);
}

int ModelBasedExtendedLearner::explore_action(std::size_t s) {
  // an untried action here, moves before STAY (STAY on a goal ends the episode)
  for (int a = 0; a < static_cast<int>(kActions); ++a)
    if (!model_[s * kActions + static_cast<std::size_t>(a)].tried) return a;
  // else the first move of a shortest known path to a state with an untried action
  const std::size_t n = family_->states();
  std::vector<int> first(n, -1);
  std::queue<std::size_t> q;
  first[s] = kStay;
  q.push(s);
  while (!q.empty()) {
    const std::size_t at = q.front();
    q.pop();
    for (int a = 0; a < 4; ++a) {
      const Known& k = model_[at * kActions + static_cast<std::size_t>(a)];
      if (!k.tried || first[k.next] >= 0) continue;
      first[k.next] = at == s ? a : first[at];
      for (int b = 0; b < static_cast<int>(kActions); ++b)
        if (!model_[k.next * kActions + static_cast<std::size_t>(b)].tried) return first[k.next];
      q.push(k.next);
    }
  }
  return static_cast<int>(env_.rng().below(kActions));  // everything reachable is known
}

void ModelBasedExtendedLearner::plan() {
  // Bellman-Ford on the recorded model, per task and known goal: exact for deterministic dynamics
  const GridDomain& d = family_->domain();
  const RewardSpec& spec = family_->spec();
  const std::size_t n = family_->states(), goals = family_->goals();
  std::vector<double> v(n);
  std::vector<double> qs(kActions);
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    Evf& q = q_[t];
    for (std::size_t g = 0; g < goals; ++g) {
      if (!known_goal_[g]) continue;
      auto value = [&](std::size_t s, int a) {
        const Known& k = model_[s * kActions + static_cast<std::size_t>(a)];
        if (!k.tried) return 0.0;  // the initial value of an untried pair
        if (d.is_terminal(s, a)) return static_cast<std::size_t>(d.goal_of(s)) == g ? tasks_[t].goal_reward[g] : spec.rbar_min;
        return k.reward + spec.gamma * v[k.next];
      };
      std::fill(v.begin(), v.end(), -std::numeric_limits<double>::infinity());
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t s = 0; s < n; ++s) {
          double best = -std::numeric_limits<double>::infinity();
          for (int a = 0; a < static_cast<int>(kActions); ++a) best = std::max(best, value(s, a));
          if (best != v[s]) {
            v[s] = best;
            changed = true;
          }
        }
      }
      for (std::size_t s = 0; s < n; ++s)
        for (int a = 0; a < static_cast<int>(kActions); ++a) {
          const std::size_t i = q.index(s, g, a);
          const double x = value(s, a);
          if (x != q.q[i]) {
            q.q[i] = x;
            trackers_[t].written(i, x);
          }
        }
    }
  }
}

LearnerProgress ModelBasedExtendedLearner::step(long n) {
  const GridDomain& d = family_->domain();
  for (long t = 0; t < n && may_continue(progress_, opt_); ++t) {
    const std::size_t s = state_;
    const int a = explore_action(s);
    const StepResult r = env_.step(a);
    ++progress_.steps;
    Known& k = model_[s * kActions + static_cast<std::size_t>(a)];
    if (!k.tried) {
      k = {true, static_cast<std::uint32_t>(r.next_state), r.terminated ? 0.0 : r.reward};
      ++tried_count_;
      if (r.terminated) known_goal_[static_cast<std::size_t>(d.goal_of(s))] = true;
      plan();
    }
    update_progress(progress_, trackers_);
    if (r.terminated || r.truncated) {
      ++progress_.episodes;
      state_ = env_.reset();
    } else {
      state_ = r.next_state;
    }
  }
  return progress_;
}

}  // namespace ta
