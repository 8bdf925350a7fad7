#include "algebra/poset_examples.hpp"

#include <algorithm>
#include <cstdint>

namespace ta {

std::vector<std::pair<std::size_t, std::size_t>> covers_of(std::size_t n, const std::function<bool(std::size_t, std::size_t)>& leq) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b || !leq(a, b)) continue;
      bool between = false;
      for (std::size_t c = 0; c < n && !between; ++c) between = c != a && c != b && leq(a, c) && leq(c, b);
      if (!between) out.emplace_back(a, b);
    }
  return out;
}

std::vector<int> ranks_of(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& covers) {
  std::vector<int> rank(n, 0);
  // a longest chain has at most n - 1 covers, so n relaxation rounds settle every rank
  for (std::size_t round = 0; round < n; ++round)
    for (auto [lo, hi] : covers) rank[hi] = std::max(rank[hi], rank[lo] + 1);
  return rank;
}

namespace {

// A poset from its order: covers and ranks derived.
Poset make(std::vector<std::string> labels, std::function<bool(std::size_t, std::size_t)> leq) {
  Poset p;
  p.labels = std::move(labels);
  p.leq = std::move(leq);
  p.covers = covers_of(p.size(), p.leq);
  p.rank = ranks_of(p.size(), p.covers);
  return p;
}

// Ancestry in a tree given by parents (-1 for the root): a <= b when a is b or an ancestor of b.
std::function<bool(std::size_t, std::size_t)> ancestry(std::vector<int> parent) {
  return [parent = std::move(parent)](std::size_t a, std::size_t b) {
    for (int x = static_cast<int>(b); x >= 0; x = parent[static_cast<std::size_t>(x)])
      if (static_cast<std::size_t>(x) == a) return true;
    return false;
  };
}

std::string letters_of(std::uint32_t mask) {
  std::string s;
  for (int i = 0; i < 4; ++i)
    if (mask >> i & 1) s += static_cast<char>('a' + i);
  return s;
}

// Every partition of {0..3} as a block number per element (restricted growth strings).
std::vector<std::vector<int>> partitions() {
  std::vector<std::vector<int>> out;
  std::vector<int> b(4, 0);
  std::function<void(int, int)> grow = [&](int i, int blocks) {
    if (i == 4) {
      out.push_back(b);
      return;
    }
    for (int k = 0; k <= blocks; ++k) {
      b[static_cast<std::size_t>(i)] = k;
      grow(i + 1, std::max(blocks, k + 1));
    }
  };
  grow(1, 1);
  return out;
}

}  // namespace

Poset rooted_tree_of_four() { return make({"a", "b", "c", "d"}, ancestry({-1, 0, 0, 2})); }

Poset chain_of_four() {
  return make({"a", "b", "c", "d"}, [](std::size_t a, std::size_t b) { return a <= b; });
}

Poset subsets_of_at_least_two() {
  std::vector<std::uint32_t> sets;
  for (std::uint32_t m = 0; m < 16; ++m)
    if (__builtin_popcount(m) >= 2) sets.push_back(m);
  std::stable_sort(sets.begin(), sets.end(), [](std::uint32_t x, std::uint32_t y) { return __builtin_popcount(x) < __builtin_popcount(y); });
  std::vector<std::string> labels;
  for (std::uint32_t m : sets) labels.push_back("{" + [&] {
    std::string s;
    for (char c : letters_of(m)) s += std::string(s.empty() ? "" : ",") + c;
    return s;
  }() + "}");
  return make(labels, [sets](std::size_t a, std::size_t b) { return (sets[a] & ~sets[b]) == 0; });
}

Poset tree_of_ten() {
  // a; b c d under a; e f under b, g h under c, i j under d
  return make({"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"}, ancestry({-1, 0, 0, 0, 1, 1, 2, 2, 3, 3}));
}

Poset partitions_of_four() {
  auto all = partitions();
  auto blocks = [](const std::vector<int>& p) { return *std::max_element(p.begin(), p.end()) + 1; };
  // finest first, so the lowest rank comes first in each row
  std::stable_sort(all.begin(), all.end(), [&](const auto& x, const auto& y) { return blocks(x) > blocks(y); });
  std::vector<std::string> labels;
  for (const auto& p : all) {
    std::string s;
    for (int k = 0; k < blocks(p); ++k) {
      std::uint32_t m = 0;
      for (int i = 0; i < 4; ++i)
        if (p[static_cast<std::size_t>(i)] == k) m |= 1u << i;
      s += (s.empty() ? "" : "|") + letters_of(m);
    }
    labels.push_back(s);
  }
  // p refines q when elements in one block of p share a block of q
  return make(labels, [all](std::size_t a, std::size_t b) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (all[a][static_cast<std::size_t>(i)] == all[a][static_cast<std::size_t>(j)] && all[b][static_cast<std::size_t>(i)] != all[b][static_cast<std::size_t>(j)]) return false;
    return true;
  });
}

namespace {

// The unique extreme element of those x with pred(x), where better(x, y) says x <= y (or >=).
int unique_extreme(const Poset& p, const std::function<bool(std::size_t)>& pred, const std::function<bool(std::size_t, std::size_t)>& below) {
  int found = -1;
  for (std::size_t x = 0; x < p.size(); ++x) {
    if (!pred(x)) continue;
    bool least = true;
    for (std::size_t y = 0; y < p.size() && least; ++y) least = !pred(y) || below(x, y);
    if (least) {
      if (found >= 0) return -1;
      found = static_cast<int>(x);
    }
  }
  return found;
}

}  // namespace

int join_of(const Poset& p, std::size_t a, std::size_t b) {
  return unique_extreme(p, [&](std::size_t x) { return p.leq(a, x) && p.leq(b, x); }, p.leq);
}

int meet_of(const Poset& p, std::size_t a, std::size_t b) {
  return unique_extreme(p, [&](std::size_t x) { return p.leq(x, a) && p.leq(x, b); }, [&](std::size_t x, std::size_t y) { return p.leq(y, x); });
}

}  // namespace ta
