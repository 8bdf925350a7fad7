#pragma once
// The EVF algebra of thesis chapter 5: join = max, meet = min, ¬Q̄ = Q̄_SUP + Q̄_INF - Q̄.
// `compose` evaluates a whole expression in one fused pass: the tensor is cut into blocks that
// fit in L1 cache and the generic `evaluate` runs once per block, so no operator ever
// materialises a full-size temporary.
#include <vector>

#include "algebra/algebra.hpp"
#include "evf/evf.hpp"
#include "evf/evf_kernels.hpp"

namespace ta {

inline constexpr std::size_t kEvfBlock = 256;

// The EVF algebra restricted to one block [offset, offset + count) of every tensor. A value is
// a pointer to `count` doubles: leaves point into the tensors themselves (no copy), results
// go to a scratch area that is reused for every block, so the working set stays in L1.
struct EvfBlockAlgebra {
  struct Value {
    const double* x;
  };
  struct Scratch {
    std::vector<double> buffer;
    std::size_t used = 0;
  };
  const Evf* sup;
  const Evf* inf;
  const std::vector<const Evf*>* bases;
  Scratch* scratch;
  std::size_t offset = 0;
  std::size_t count = 0;

  Value top() const { return {sup->q.data() + offset}; }
  Value bottom() const { return {inf->q.data() + offset}; }
  Value base(int i) const { return {bases->at(static_cast<std::size_t>(i))->q.data() + offset}; }
  Value join(Value a, Value b) const {
    double* r = fresh();
    kernels::max(a.x, b.x, r, count);
    return {r};
  }
  Value meet(Value a, Value b) const {
    double* r = fresh();
    kernels::min(a.x, b.x, r, count);
    return {r};
  }
  Value complement(Value a) const {
    double* r = fresh();
    kernels::complement(sup->q.data() + offset, inf->q.data() + offset, a.x, r, count);
    return {r};
  }

 private:
  double* fresh() const {
    double* p = scratch->buffer.data() + scratch->used;
    scratch->used += kEvfBlock;
    return p;
  }
};

// Zero-shot composition: the EVF of an expression over base EVFs (Theorems 5.2.1-5.2.3).
Evf compose(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf);
void compose_into(const TaskExpr& expr, const std::vector<const Evf*>& bases, const Evf& sup, const Evf& inf, Evf& out);

// The isomorphism of thesis section 5.3: Q̄_H(s, g, a) = Q̄_SUP if g ∈ H else Q̄_INF.
Evf evf_of_goal_set(const GoalSet& desired, const Evf& sup, const Evf& inf);

}  // namespace ta
