#include "evf/evf_algebra.hpp"

#include <cstdint>
#include <stdexcept>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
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

namespace {
// The result is written once and not read back soon: streaming stores skip the read-for-ownership
// of every output line, which is a sixth of the memory traffic of a five-operand expression.
void store_streaming(const double* from, double* to, std::size_t n) {
#if defined(__SSE2__)
  if (reinterpret_cast<std::uintptr_t>(to) % 16 == 0) {
    std::size_t i = 0;
    for (; i + 2 <= n; i += 2) _mm_stream_pd(to + i, _mm_loadu_pd(from + i));
    for (; i < n; ++i) to[i] = from[i];
    return;
  }
#endif
  std::copy_n(from, n, to);
}
void finish_streaming() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}
}  // namespace

void compose_into(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf, Evf& out) {
  check_shapes(bases, sup, inf);
  if (out.q.size() != sup.q.size()) out = Evf(sup.states, sup.goals);
  // every operator takes at most one scratch block per evaluation (xor takes four)
  EvfBlockAlgebra::Scratch scratch;
  scratch.buffer.resize(4 * static_cast<std::size_t>(expr.operators() + 1) * kEvfBlock);
  EvfBlockAlgebra alg{&sup, &inf, &bases, &scratch};
  const std::size_t n = sup.q.size();
  for (std::size_t offset = 0; offset < n; offset += kEvfBlock) {
    alg.offset = offset;
    alg.count = std::min(kEvfBlock, n - offset);
    scratch.used = 0;
    const auto block = evaluate(expr, alg);
    store_streaming(block.x, out.q.data() + offset, alg.count);
  }
  finish_streaming();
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
