#pragma once
// How far a set of EVFs is from a Boolean algebra, measured: for each axiom the largest
// |left - right| over every entry of Q̄ and sampled choices of base tasks, and for the
// homomorphism the largest |composed - exact| over the lattice's tasks, with where it happens.
// Exact EVFs on deterministic, sparse-reward domains give 0 up to rounding; slip, dense rewards
// and learning error show up here.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "algebra/task_lattice.hpp"
#include "evf/evf.hpp"
#include "problem/task_family.hpp"

namespace ta {

// A law's largest error at or below this is the floating point's round-off (1e-15 on exact
// EVFs), not a violation.
inline constexpr double kLawRoundOff = 1e-9;
// A law check's samples shrink on large maps so it takes seconds, not minutes: the tasks solved
// directly and each law's instances, counted in EVF values (samples x |S| x |G| x 5).
inline constexpr std::size_t kLawTaskValues = 20'000'000, kLawInstanceValues = 10'000'000;

struct LawResult {
  std::string name;         // e.g. "complement  a ∨ ¬a = ⊤"
  bool homomorphism = false;
  double max_error = 0;     // largest absolute difference of Q̄ values
  bool holds() const { return max_error <= kLawRoundOff; }
  std::string worst;        // the instance (expression) where it is largest
  std::size_t instances = 0;
  std::vector<double> per_state;  // largest error per state, over goals, actions and instances
};

struct LawReport {
  std::vector<LawResult> laws;
};

// bases: the learned EVFs of the lattice's base tasks (in order); sup, inf: the learned bounds.
// progress(done, total) may throw to stop early. sparse: the family whose rewards the composed
// policies are judged in (the same dynamics without a dense internal reward; default: family).
LawReport check_laws(const TaskFamily& family, const TaskLattice& lattice, const std::vector<const Evf*>& bases, const Evf& sup,
                     const Evf& inf, std::uint64_t seed, const std::function<void(std::size_t, std::size_t)>& progress = {},
                     std::size_t max_instances = 64, const TaskFamily* sparse = nullptr);

}  // namespace ta
