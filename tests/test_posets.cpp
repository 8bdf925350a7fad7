// The order-theory examples of thesis 2.3: their covers, and which of them are (semi-)lattices.
#include <doctest/doctest.h>

#include "algebra/poset_examples.hpp"

using namespace ta;

namespace {

bool every_pair_has(const Poset& p, int (*bound)(const Poset&, std::size_t, std::size_t)) {
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = 0; b < p.size(); ++b)
      if (bound(p, a, b) < 0) return false;
  return true;
}

std::size_t index_of(const Poset& p, const std::string& label) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.labels[i] == label) return i;
  FAIL("no element " << label);
  return 0;
}

}  // namespace

TEST_CASE("Fig. 2.2: the chain is a well order, the rooted tree only a partial order") {
  const Poset chain = chain_of_four(), tree = rooted_tree_of_four();
  CHECK(chain.covers.size() == 3);
  CHECK(chain.rank == std::vector<int>{0, 1, 2, 3});
  // in the tree b and c are incomparable
  CHECK_FALSE(tree.leq(1, 2));
  CHECK_FALSE(tree.leq(2, 1));
  CHECK(tree.leq(0, 3));
  CHECK(tree.covers.size() == 3);  // a-b, a-c, c-d: a-d is implied, not a cover
  CHECK(tree.rank == std::vector<int>{0, 1, 1, 2});
}

TEST_CASE("Fig. 2.3: subsets with at least 2 of 4 elements form a join semi-lattice, not a meet one") {
  const Poset p = subsets_of_at_least_two();
  CHECK(p.size() == 11);
  CHECK(p.covers.size() == 16);  // each pair in 2 triples, each triple in the whole set
  CHECK(every_pair_has(p, join_of));
  CHECK_FALSE(every_pair_has(p, meet_of));
  CHECK(meet_of(p, index_of(p, "{a,b}"), index_of(p, "{c,d}")) == -1);
  CHECK(join_of(p, index_of(p, "{a,b}"), index_of(p, "{a,c}")) == static_cast<int>(index_of(p, "{a,b,c}")));
}

TEST_CASE("Fig. 2.4: a tree of 10 nodes is a meet semi-lattice (deepest common ancestor)") {
  const Poset p = tree_of_ten();
  CHECK(p.size() == 10);
  CHECK(p.covers.size() == 9);
  CHECK(every_pair_has(p, meet_of));
  CHECK_FALSE(every_pair_has(p, join_of));
  CHECK(meet_of(p, index_of(p, "e"), index_of(p, "f")) == static_cast<int>(index_of(p, "b")));
  CHECK(meet_of(p, index_of(p, "e"), index_of(p, "j")) == static_cast<int>(index_of(p, "a")));
}

TEST_CASE("Fig. 2.5: the 15 partitions of 4 elements form a lattice under refinement") {
  const Poset p = partitions_of_four();
  CHECK(p.size() == 15);  // the Bell number B4
  // a cover merges two blocks: 6 from the finest, 3 from each of the six 3-block partitions, 1 from each of seven 2-block ones
  CHECK(p.covers.size() == 31);
  CHECK(every_pair_has(p, join_of));
  CHECK(every_pair_has(p, meet_of));
  CHECK(p.labels.front() == "a|b|c|d");
  CHECK(p.labels.back() == "abcd");
  CHECK(p.rank.back() == 3);
  CHECK(join_of(p, index_of(p, "ab|c|d"), index_of(p, "a|b|cd")) == static_cast<int>(index_of(p, "ab|cd")));
  CHECK(meet_of(p, index_of(p, "ab|cd"), index_of(p, "ac|bd")) == static_cast<int>(index_of(p, "a|b|c|d")));
}
