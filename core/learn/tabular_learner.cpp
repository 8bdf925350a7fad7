#include "learn/tabular_learner.hpp"

#include <cmath>
#include <stdexcept>

namespace ta {

namespace {

// ε-greedy over a row of 5 action values; uniform when the row is not yet meaningful.
int choose(Rng& rng, double epsilon, const double* values) {
  if (!values || rng.uniform() < epsilon) return static_cast<int>(rng.below(kActions));
  return greedy_action(values);
}

void check_options(const LearnerOptions& o, std::size_t size) {
  if (!(o.alpha > 0.0 && o.alpha <= 1.0)) throw std::invalid_argument("alpha must be in (0, 1]");
  if (!(o.epsilon >= 0.0 && o.epsilon <= 1.0)) throw std::invalid_argument("epsilon must be in [0, 1]");
  if (o.target && o.target->size() != size) throw std::invalid_argument("the convergence target has the wrong size");
}

}  // namespace

ExtendedQLearning::ExtendedQLearning(const TaskFamily& family, Task task, LearnerOptions opt)
    : ExtendedQLearning(family, std::vector<Task>{std::move(task)}, opt,
                        opt.target ? std::vector<const std::vector<double>*>{opt.target} : std::vector<const std::vector<double>*>{}) {}

ExtendedQLearning::ExtendedQLearning(const TaskFamily& family, std::vector<Task> tasks, LearnerOptions opt,
                                     std::vector<const std::vector<double>*> targets)
    : family_(&family), tasks_(std::move(tasks)), opt_(opt),
      env_(family, tasks_.empty() ? Task{} : tasks_[0], opt.episode_step_limit), known_(family.goals(), false) {
  if (tasks_.empty()) throw std::invalid_argument("extended Q-learning needs at least one task");
  if (!targets.empty() && targets.size() != tasks_.size()) throw std::invalid_argument("one convergence target per task");
  for (const auto& t : tasks_)
    if (t.stops != tasks_[0].stops) throw std::invalid_argument("tasks learned from one stream must share their absorbing set");
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    q_.emplace_back(family.states(), family.goals());
    LearnerOptions check = opt_;
    check.target = targets.empty() ? nullptr : targets[t];
    check_options(check, q_.back().size());
    trackers_.emplace_back(q_.back().q, check.target, opt_.tolerance);
  }
  if (opt_.all_goals_known)
    for (std::size_t g = 0; g < family.goals(); ++g) {
      known_[g] = true;
      known_list_.push_back(g);
    }
  state_ = env_.reset(opt_.seed);
}

ConvergenceTracker::ConvergenceTracker(const std::vector<double>& table, const std::vector<double>* target, double tolerance)
    : target_(target), tolerance_(tolerance) {
  if (!target_) return;
  wrong_.resize(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    wrong_[i] = std::abs(table[i] - (*target_)[i]) > tolerance_;
    wrong_count_ += wrong_[i];
  }
}

void ConvergenceTracker::written(std::size_t i, double v) {
  if (!std::isfinite(v)) diverged_ = true;
  if (!target_) return;
  const bool wrong = std::abs(v - (*target_)[i]) > tolerance_;
  wrong_count_ += static_cast<long>(wrong) - static_cast<long>(wrong_[i]);
  wrong_[i] = wrong;
}

void update_progress(LearnerProgress& p, const std::vector<ConvergenceTracker>& trackers) {
  bool all = true, bad = false;
  for (const auto& tr : trackers) {
    all = all && tr.converged();
    bad = bad || tr.diverged();
  }
  p.converged = all;
  p.diverged = bad;
}

LearnerProgress ExtendedQLearning::step(long n) {
  const GridDomain& d = family_->domain();
  const RewardSpec& spec = family_->spec();
  const std::size_t goals = family_->goals();
  double row[kActions];
  for (long t = 0; t < n && may_continue(progress_, opt_); ++t) {
    const std::size_t s = state_;
    // greedy over the goals met so far, on the first task: max_{g ∈ G} Q̄(s, g, a)
    const double* values = nullptr;
    if (!known_list_.empty() && opt_.epsilon < 1.0) {
      for (std::size_t a = 0; a < kActions; ++a) row[a] = -INFINITY;
      for (auto g : known_list_)
        for (std::size_t a = 0; a < kActions; ++a) row[a] = std::max(row[a], q_[0].q[(s * goals + g) * kActions + a]);
      values = row;
    }
    const int a = choose(env_.rng(), values ? opt_.epsilon : 1.0, values);
    const StepResult r = env_.step(a);
    ++progress_.steps;
    const int stopped_at = r.terminated ? d.goal_of(s) : -1;
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      std::vector<double>& q = q_[k].q;
      // every task sees the same transition; only a terminal reward is task-specific
      const double reward = r.terminated ? tasks_[k].goal_reward[static_cast<std::size_t>(stopped_at)] : r.reward;
      for (auto g : known_list_) {
        const std::size_t i = (s * goals + g) * kActions + static_cast<std::size_t>(a);
        double target;
        if (r.terminated) {
          target = static_cast<std::size_t>(stopped_at) == g ? reward : spec.rbar_min;
        } else {
          const double* next = &q[(r.next_state * goals + g) * kActions];
          double best = next[0];
          for (std::size_t b = 1; b < kActions; ++b) best = std::max(best, next[b]);
          target = reward + spec.gamma * best;
        }
        q[i] += opt_.alpha * (target - q[i]);
        trackers_[k].written(i, q[i]);
      }
    }
    update_progress(progress_, trackers_);
    if (r.terminated || r.truncated) {
      // G ← G ∪ {s}: the goal joins the set once its episode is over
      if (r.terminated && !known_[static_cast<std::size_t>(stopped_at)]) {
        known_[static_cast<std::size_t>(stopped_at)] = true;
        known_list_.push_back(static_cast<std::size_t>(stopped_at));
      }
      ++progress_.episodes;
      state_ = env_.reset();
    } else {
      state_ = r.next_state;
    }
  }
  return progress_;
}

QLearning::QLearning(const TaskFamily& family, Task task, LearnerOptions opt)
    : family_(&family), opt_(opt), env_(family, std::move(task), opt.episode_step_limit),
      q_(family.states() * kActions, 0.0), tracker_((check_options(opt, q_.size()), q_), opt.target, opt.tolerance) {
  state_ = env_.reset(opt_.seed);
}

LearnerProgress QLearning::step(long n) {
  const double gamma = family_->spec().gamma;
  for (long t = 0; t < n && may_continue(progress_, opt_); ++t) {
    const std::size_t s = state_;
    const int a = choose(env_.rng(), opt_.epsilon, &q_[s * kActions]);
    const StepResult r = env_.step(a);
    ++progress_.steps;
    const std::size_t i = s * kActions + static_cast<std::size_t>(a);
    double target = r.reward;
    if (!r.terminated) {
      const double* next = &q_[r.next_state * kActions];
      double best = next[0];
      for (std::size_t b = 1; b < kActions; ++b) best = std::max(best, next[b]);
      target += gamma * best;
    }
    q_[i] += opt_.alpha * (target - q_[i]);
    tracker_.written(i, q_[i]);
    progress_.converged = tracker_.converged();
    progress_.diverged = tracker_.diverged();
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
