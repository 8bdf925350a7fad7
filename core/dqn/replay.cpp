#include "dqn/replay.hpp"

namespace ta::dqn {

void Ring::add(const Transition& t, std::size_t capacity) {
  if (items.size() < capacity) items.push_back(t);
  else items[next] = t;
  next = (next + 1) % capacity;
}

std::vector<Transition> NStepWindow::step(const BoardState& now, int action, double reward, const BoardState& next, bool done, bool truncated, int collected) {
  waiting_.push_back({now, static_cast<std::uint8_t>(action), static_cast<float>(reward)});
  if (done || truncated) return emit(waiting_.size(), next, done, done ? collected : -1);
  if (waiting_.size() >= static_cast<std::size_t>(n_)) return emit(1, next, false, -1);
  return {};
}

std::vector<Transition> NStepWindow::emit(std::size_t count, const BoardState& next, bool done, int collected) {
  std::vector<Transition> out;
  for (std::size_t first = 0; first < count; ++first) {
    double prefix = 0, discount = 1;
    for (std::size_t i = first; i + 1 < waiting_.size(); ++i, discount *= gamma_) prefix += discount * waiting_[i].reward;
    out.push_back({waiting_[first].now, next, waiting_[first].action, done, static_cast<std::int8_t>(collected), waiting_.back().reward, static_cast<float>(prefix),
                   static_cast<std::uint8_t>(waiting_.size() - first)});
  }
  waiting_.erase(waiting_.begin(), waiting_.begin() + static_cast<std::ptrdiff_t>(count));
  return out;
}

}  // namespace ta::dqn
