#include "support/goal_set.hpp"

#include <bit>
#include <stdexcept>

namespace ta {

GoalSet::GoalSet(std::size_t goal_count, bool all)
    : size_(goal_count), words_((goal_count + 63) / 64, all ? ~std::uint64_t{0} : 0) {
  clear_padding();
}

void GoalSet::clear_padding() {
  if (size_ % 64 != 0) words_.back() &= (std::uint64_t{1} << (size_ % 64)) - 1;
}

std::size_t GoalSet::count() const {
  std::size_t n = 0;
  for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
  return n;
}

std::vector<std::size_t> GoalSet::members() const {
  std::vector<std::size_t> out;
  for (std::size_t g = 0; g < size_; ++g)
    if (contains(g)) out.push_back(g);
  return out;
}

static void check_same(std::size_t a, std::size_t b) {
  if (a != b) throw std::invalid_argument("goal sets over different goal counts");
}

GoalSet GoalSet::operator|(const GoalSet& o) const {
  check_same(size_, o.size_);
  GoalSet r = *this;
  for (std::size_t i = 0; i < words_.size(); ++i) r.words_[i] |= o.words_[i];
  return r;
}

GoalSet GoalSet::operator&(const GoalSet& o) const {
  check_same(size_, o.size_);
  GoalSet r = *this;
  for (std::size_t i = 0; i < words_.size(); ++i) r.words_[i] &= o.words_[i];
  return r;
}

GoalSet GoalSet::complement() const {
  GoalSet r = *this;
  for (auto& w : r.words_) w = ~w;
  r.clear_padding();
  return r;
}

bool GoalSet::subset_of(const GoalSet& o) const {
  check_same(size_, o.size_);
  for (std::size_t i = 0; i < words_.size(); ++i)
    if (words_[i] & ~o.words_[i]) return false;
  return true;
}

}  // namespace ta
