#pragma once
// The EVF algebra of thesis chapter 5: join = max, meet = min, ¬Q̄ = Q̄_SUP + Q̄_INF - Q̄.
// `compose` evaluates a whole expression in one fused pass: the tensor is cut into blocks that
// fit in L1 cache and the generic `evaluate` runs once per block, so no operator ever
// materialises a full-size temporary.
#include <array>
#include <vector>

#include "algebra.hpp"
#include "evf.hpp"

namespace ta {

inline constexpr std::size_t kEvfBlock = 256;

// The EVF algebra restricted to one block [offset, offset + count) of every tensor.
struct EvfBlockAlgebra {
  struct Value {
    std::array<double, kEvfBlock> x;
  };
  const Evf* sup;
  const Evf* inf;
  const std::vector<const Evf*>* bases;
  std::size_t offset = 0;
  std::size_t count = 0;

  Value load(const Evf& e) const {
    Value v;
    std::copy_n(e.q.data() + offset, count, v.x.data());
    // the last block may be short: keep its tail defined
    if (count < kEvfBlock) std::fill(v.x.begin() + static_cast<std::ptrdiff_t>(count), v.x.end(), 0.0);
    return v;
  }
  Value top() const { return load(*sup); }
  Value bottom() const { return load(*inf); }
  Value base(int i) const { return load(*bases->at(static_cast<std::size_t>(i))); }
  Value join(const Value& a, const Value& b) const {
    Value r;
    for (std::size_t i = 0; i < kEvfBlock; ++i) r.x[i] = a.x[i] > b.x[i] ? a.x[i] : b.x[i];
    return r;
  }
  Value meet(const Value& a, const Value& b) const {
    Value r;
    for (std::size_t i = 0; i < kEvfBlock; ++i) r.x[i] = a.x[i] < b.x[i] ? a.x[i] : b.x[i];
    return r;
  }
  Value complement(const Value& a) const {
    Value r;
    const double* s = sup->q.data() + offset;
    const double* n = inf->q.data() + offset;
    for (std::size_t i = 0; i < count; ++i) r.x[i] = (s[i] + n[i]) - a.x[i];
    std::fill(r.x.begin() + static_cast<std::ptrdiff_t>(count), r.x.end(), 0.0);
    return r;
  }
};

// Zero-shot composition: the EVF of an expression over base EVFs (Theorems 5.2.1-5.2.3).
Evf compose(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf);
void compose_into(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf, Evf& out);

// The isomorphism of thesis section 5.3: Q̄_H(s, g, a) = Q̄_SUP if g ∈ H else Q̄_INF.
Evf evf_of_goal_set(const GoalSet& desired, const Evf& sup, const Evf& inf);

}  // namespace ta
