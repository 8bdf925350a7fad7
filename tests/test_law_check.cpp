#include <doctest/doctest.h>

#include "algebra/task_lattice.hpp"
#include "evf/exact_solver.hpp"
#include "fixtures.hpp"
#include "algebra/boolean_laws.hpp"
#include "evf/law_check.hpp"

using namespace ta;
using namespace ta::test;

namespace {

LawReport report_for(const Scenario& sc, double perturb = 0) {
  const TaskLattice lattice = map_generators(sc.domain.map()).lattice;
  std::vector<Evf> bases;
  for (const auto& s : lattice.bases().sets) bases.push_back(solve_evf(sc.family, boolean_task(s, sc.family.spec())));
  if (perturb != 0) bases[0].q[7] += perturb;
  std::vector<const Evf*> ptrs;
  for (const auto& b : bases) ptrs.push_back(&b);
  const Evf sup = solve_evf(sc.family, task_sup(sc.domain.goal_count(), sc.family.spec()));
  const Evf inf = solve_evf(sc.family, task_inf(sc.domain.goal_count(), sc.family.spec()));
  return check_laws(sc.family, lattice, ptrs, sup, inf, 1);
}

const LawResult& law(const LawReport& r, const std::string& prefix) {
  for (const auto& l : r.laws)
    if (l.name.rfind(prefix, 0) == 0) return l;
  throw std::runtime_error("no law " + prefix);
}

}  // namespace

TEST_CASE("exact EVFs of a deterministic sparse domain satisfy every law and the homomorphism") {
  const Scenario sc("four-rooms", TaskClass::Dsp);
  const LawReport r = report_for(sc);
  CHECK(r.laws.size() == boolean_laws().size() + 4);  // the laws, the homomorphism, recovery, acting, learning error
  for (const auto& l : r.laws) {
    CAPTURE(l.name);
    CHECK(l.instances > 0);
    CHECK(l.max_error <= 1e-12);
    CHECK(l.per_state.size() == sc.domain.state_count());
  }
  CHECK(law(r, "homomorphism").instances == 16);
}

TEST_CASE("slip keeps the EVF homomorphism but breaks recovering the task's Q* as max over goals") {
  // every goal-g path costs the same in every task (only r(g) differs), so composition stays
  // exact; the optimal policy of a many-goal task, though, hedges between goals under slip
  const Scenario sc("four-rooms", TaskClass::Dsp, 0.3);
  const LawReport r = report_for(sc);
  CHECK(law(r, "homomorphism").max_error <= 1e-9);
  CHECK(law(r, "recovery").max_error > 1e-3);
  CHECK(law(report_for(Scenario("four-rooms", TaskClass::Dsp)), "recovery").max_error <= 1e-9);
  // and acting on the composed EVFs is no longer quite optimal (the slip sweep's 0.0025 on the mean)
  MESSAGE("slip 0.3: largest V* - V of a composed policy " << law(r, "acting").max_error);
  CHECK(law(r, "acting").max_error > 1e-4);
  CHECK(law(r, "acting").max_error < 1.0);
  CHECK(law(r, "De Morgan").max_error <= 1e-12);
  CHECK(law(r, "learning error").max_error <= 1e-12);
}

TEST_CASE("a perturbed base EVF shows up as a learning error and a complement violation where it was changed") {
  const Scenario sc("four-rooms", TaskClass::Dsp);
  const LawReport r = report_for(sc, 0.5);
  CHECK(law(r, "learning error").max_error == doctest::Approx(0.5));
  const LawResult& c = law(r, "complement  a ∨ ¬a");
  CHECK(c.max_error == doctest::Approx(0.5));
  // entry 7 belongs to state 7 / (goals * 5)
  const std::size_t state = 7 / (sc.domain.goal_count() * kActions);
  CHECK(c.per_state[state] == doctest::Approx(0.5));
  CHECK(c.per_state[state + 1] <= 1e-12);
}

TEST_CASE("a dense internal reward: the EVFs still compose, and on Four Rooms the policies stay optimal in the sparse task") {
  const Scenario sc("four-rooms", TaskClass::Dsp);
  const TaskFamily dense(sc.domain, sc.family.spec(), dense_internal_bonus(sc.domain));
  const TaskLattice lattice = map_generators(sc.domain.map()).lattice;
  std::vector<Evf> bases;
  for (const auto& s : lattice.bases().sets) bases.push_back(solve_evf(dense, boolean_task(s, dense.spec())));
  std::vector<const Evf*> ptrs;
  for (const auto& b : bases) ptrs.push_back(&b);
  const Evf sup = solve_evf(dense, task_sup(sc.domain.goal_count(), dense.spec()));
  const Evf inf = solve_evf(dense, task_inf(sc.domain.goal_count(), dense.spec()));
  const LawReport r = check_laws(dense, lattice, ptrs, sup, inf, 1, {}, 64, &sc.family);
  CHECK(law(r, "homomorphism").max_error <= 1e-9);
  // the bonus is the same for every task, so it moves no greedy choice here (measured: 0)
  CHECK(law(r, "acting").max_error <= 1e-9);
  CHECK(law(r, "acting").instances == 16);
  MESSAGE("dense internal reward: largest V* - V in the sparse task " << law(r, "acting").max_error << " (" << law(r, "acting").worst << ")");
}
