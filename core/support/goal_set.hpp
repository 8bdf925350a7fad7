#pragma once
// A set of goals as a bitset over goal indices (the power-set algebra P(G) of thesis section 3.5).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ta {

class GoalSet {
 public:
  GoalSet() = default;
  explicit GoalSet(std::size_t goal_count, bool all = false);

  std::size_t universe() const { return size_; }
  bool contains(std::size_t g) const { return (words_[g / 64] >> (g % 64)) & 1U; }
  void insert(std::size_t g) { words_[g / 64] |= std::uint64_t{1} << (g % 64); }
  void erase(std::size_t g) { words_[g / 64] &= ~(std::uint64_t{1} << (g % 64)); }
  std::size_t count() const;
  bool empty() const { return count() == 0; }
  std::vector<std::size_t> members() const;

  GoalSet operator|(const GoalSet& o) const;
  GoalSet operator&(const GoalSet& o) const;
  GoalSet complement() const;
  bool subset_of(const GoalSet& o) const;
  bool operator==(const GoalSet& o) const = default;
  auto operator<=>(const GoalSet& o) const = default;

 private:
  void clear_padding();
  std::size_t size_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace ta
