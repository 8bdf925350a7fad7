#pragma once
// The order-theory examples of thesis 2.3 (Figs. 2.2-2.5) as finite posets: each element's label
// and rank (its height in a Hasse diagram) and the cover relation computed from the order.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ta {

struct Poset {
  std::vector<std::string> labels;
  std::vector<int> rank;                                    // lowest elements 0
  std::vector<std::pair<std::size_t, std::size_t>> covers;  // (lower, upper): upper covers lower
  // a <= b
  std::function<bool(std::size_t, std::size_t)> leq;
  std::size_t size() const { return labels.size(); }
};

// The cover relation of `leq` on n elements: a < b with nothing strictly between.
std::vector<std::pair<std::size_t, std::size_t>> covers_of(std::size_t n, const std::function<bool(std::size_t, std::size_t)>& leq);
// Ranks as the length of the longest chain below each element.
std::vector<int> ranks_of(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& covers);

// Fig. 2.2(a): a single-rooted tree on a, b, c, d (a below b and c, c below d): a partial order.
Poset rooted_tree_of_four();
// Fig. 2.2(b): the chain a < b < c < d: a well order.
Poset chain_of_four();
// Fig. 2.3: the subsets of {a, b, c, d} with at least 2 elements under inclusion (a join semi-lattice).
Poset subsets_of_at_least_two();
// Fig. 2.4: a tree with 10 nodes, root a, ordered by ancestry (a meet semi-lattice: meet = deepest
// common ancestor).
Poset tree_of_ten();
// Fig. 2.5: the partitions of {a, b, c, d} ordered by refinement (finest lowest): a lattice of 15.
Poset partitions_of_four();

// The least upper bound of a and b (-1 when there is none or it is not unique).
int join_of(const Poset& p, std::size_t a, std::size_t b);
// The greatest lower bound of a and b (-1 when there is none or it is not unique).
int meet_of(const Poset& p, std::size_t a, std::size_t b);

}  // namespace ta
