#include "evf_algebra.hpp"

#include <stdexcept>
#include <string>

namespace ta {

namespace {
void check_shapes(const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf) {
  auto same = [&](const Evf& e) { return e.states == sup.states && e.goals == sup.goals && e.q.size() == sup.q.size(); };
  if (!same(inf)) throw std::invalid_argument("Q̄_SUP and Q̄_INF have different shapes");
  for (std::size_t i = 0; i < bases.size(); ++i)
    if (!bases[i] || !same(*bases[i])) throw std::invalid_argument("base EVF " + std::to_string(i) + " is missing or has another shape");
}
}  // namespace

void compose_into(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf, Evf& out) {
  check_shapes(bases, sup, inf);
  if (out.q.size() != sup.q.size()) out = Evf(sup.states, sup.goals);
  EvfBlockAlgebra alg{&sup, &inf, &bases};
  const std::size_t n = sup.q.size();
  for (std::size_t offset = 0; offset < n; offset += kEvfBlock) {
    alg.offset = offset;
    alg.count = std::min(kEvfBlock, n - offset);
    const auto block = evaluate(expr, alg);
    std::copy_n(block.x.data(), alg.count, out.q.data() + offset);
  }
}

Evf compose(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf) {
  Evf out(sup.states, sup.goals);
  compose_into(expr, bases, sup, inf, out);
  return out;
}

Evf evf_of_goal_set(const GoalSet& desired, const Evf& sup, const Evf& inf) {
  if (desired.universe() != sup.goals) throw std::invalid_argument("goal set and EVF have different goal counts");
  Evf out(sup.states, sup.goals);
  for (std::size_t s = 0; s < sup.states; ++s)
    for (std::size_t g = 0; g < sup.goals; ++g) {
      const Evf& from = desired.contains(g) ? sup : inf;
      for (int a = 0; a < static_cast<int>(kActions); ++a) out.at(s, g, a) = from.at(s, g, a);
    }
  return out;
}

}  // namespace ta
