#include "learn/learning_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "evf/exact_solver.hpp"
#include "learn/model_learner.hpp"
#include "learn/tabular_learner.hpp"

namespace ta {
LearningRun::LearningRun(const TaskFamily& family, std::vector<Task> tasks, LearnerKind kind, const LearnerOptions& opt)
    : family_(&family), tasks_(std::move(tasks)), kind_(kind), opt_(opt) {
  if (kind == LearnerKind::Ql) throw std::invalid_argument("a learning run learns EVFs: exact, eql, stream or model");
  if (tasks_.empty()) throw std::invalid_argument("a learning run needs at least one task");
  for (const auto& t : tasks_) exact_.push_back(solve_evf(family, t));
  std::vector<const std::vector<double>*> targets;
  for (const auto& e : exact_) targets.push_back(&e.q);
  LearnerOptions lo = opt;
  if (kind == LearnerKind::Eql) {
    lo.target = targets[0];
    eql_ = std::make_unique<ExtendedQLearning>(family, tasks_[0], lo);
  } else if (kind == LearnerKind::Stream) {
    eql_ = std::make_unique<ExtendedQLearning>(family, tasks_, lo, targets);
  } else if (kind == LearnerKind::Model) {
    model_ = std::make_unique<ModelBasedExtendedLearner>(family, tasks_, lo, targets);
  }
}

LearningRun::~LearningRun() = default;

long LearningRun::samples() const {
  if (eql_) return finished_samples_ + eql_->progress().steps;
  if (model_) return model_->progress().steps;
  return finished_samples_;
}

void LearningRun::step(long n) {
  if (finished_ || n <= 0) return;
  LearnerOptions lo = opt_;
  auto budget_left = [&](const LearnerProgress& p) { return opt_.max_steps - p.steps; };
  switch (kind_) {
    case LearnerKind::Exact:
      finished_ = true;
      return;
    case LearnerKind::Ql:
      return;
    case LearnerKind::Model: {
      const auto p = model_->step(std::min(n, budget_left(model_->progress())));
      if (!may_continue(p, lo) || budget_left(p) <= 0) {
        finished_ = true;
        converged_ = p.converged;
      }
      return;
    }
    case LearnerKind::Stream:
    case LearnerKind::Eql: {
      const auto p = eql_->step(std::min(n, budget_left(eql_->progress())));
      if (may_continue(p, lo) && budget_left(p) > 0) return;
      converged_ = converged_ && p.converged;
      if (kind_ == LearnerKind::Stream) {
        finished_ = true;
        return;
      }
      // eql: one run per task, seeded as learn_tables seeds them
      done_.push_back(eql_->snapshot());
      finished_samples_ += p.steps;
      if (++current_ == tasks_.size()) {
        eql_.reset();
        current_ = tasks_.size() - 1;
        finished_ = true;
        return;
      }
      lo.seed = opt_.seed + current_;
      lo.target = &exact_[current_].q;
      eql_ = std::make_unique<ExtendedQLearning>(*family_, tasks_[current_], lo);
      return;
    }
  }
}

std::vector<Evf> LearningRun::snapshot() const {
  if (kind_ == LearnerKind::Exact) return finished_ ? exact_ : std::vector<Evf>(tasks_.size(), Evf(family_->states(), family_->goals()));
  std::vector<Evf> out;
  if (kind_ == LearnerKind::Model) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) out.push_back(model_->evf(i));
    return out;
  }
  if (kind_ == LearnerKind::Stream) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) out.push_back(eql_->evf(i));
    return out;
  }
  out = done_;
  if (eql_) out.push_back(eql_->evf());
  while (out.size() < tasks_.size()) out.emplace_back(family_->states(), family_->goals());
  return out;
}

std::vector<double> LearningRun::converged_fractions() const {
  const double tol = LearnerOptions{}.tolerance;
  const std::vector<Evf> now = snapshot();
  std::vector<double> out(tasks_.size(), 0.0);
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (kind_ == LearnerKind::Eql && !finished_ && i != current_) {
      out[i] = i < current_ ? 1.0 : 0.0;
      continue;
    }
    std::size_t close = 0;
    const auto& q = now[i].q;
    const auto& target = exact_[i].q;
    for (std::size_t k = 0; k < q.size(); ++k) close += std::abs(q[k] - target[k]) <= tol;
    out[i] = q.empty() ? 1.0 : static_cast<double>(close) / static_cast<double>(q.size());
  }
  return out;
}

}  // namespace ta
