// demo: the 16 Four Rooms tasks, composed zero-shot from the EVFs of T and L (thesis 5.3).
#include <cstdio>
#include <iostream>

#include "algebra/task_lattice.hpp"
#include "cli_common.hpp"
#include "evf/exact_solver.hpp"
#include "problem/map_catalog.hpp"
#include "evf/verify.hpp"

namespace ta::cli {

namespace {

int demo(const GridMap& map, TaskClass task_class) {
  const GridDomain domain(map);
  const TaskFamily family(domain, RewardSpec::for_class(task_class, domain.diameter()));
  const RewardSpec& spec = family.spec();
  const std::size_t n = domain.goal_count();
  const TaskLattice lattice = map_generators(map).lattice;
  const auto& names = lattice.bases().names;

  std::printf("\n%s, %s tasks: step reward %g, goal rewards %g / %g, gamma %g, rbar_min %g (diameter %d)\n",
              map.name.c_str(), class_name(task_class), spec.step_reward, spec.r_empty, spec.r_full, spec.gamma,
              spec.rbar_min, domain.diameter());
  std::printf("learned once: Q_SUP, Q_INF and the EVFs of");
  for (const auto& name : names) std::printf(" %s", name.c_str());
  std::printf("; everything below is composed, not learned.\n\n");

  const Evf sup = solve_evf(family, task_sup(n, spec));
  const Evf inf = solve_evf(family, task_inf(n, spec));
  std::vector<Evf> evfs;
  std::vector<const Evf*> ptrs;
  for (const auto& set : lattice.bases().sets) evfs.push_back(solve_evf(family, boolean_task(set, spec)));
  for (const auto& e : evfs) ptrs.push_back(&e);

  std::printf("%-6s %-22s %-10s %12s %12s %10s %10s\n", "goals", "expression", "desired", "optimal V*", "composed",
              "optimal", "max|dQ|");
  std::printf("%-6s %-22s %-10s %12s %12s %10s %10s\n", "", "", "", "mean return", "mean return", "starts", "");
  std::vector<GoalSet> tasks;
  for (const auto& t : lattice.enumerate(8)) tasks.push_back(t.goals);
  int all_good = 0;
  for (const ComposedTaskCheck& c : check_composed_tasks(family, lattice, ptrs, sup, inf, tasks)) {
    std::string bits, desired;
    for (std::size_t g = 0; g < n; ++g) {
      bits += c.goals.contains(g) ? '1' : '0';
      if (c.goals.contains(g)) desired += map.goal_label(g);
    }
    const std::string expr = print_expr(c.expression.expr, names, Notation::Unicode);
    // pad by characters, not bytes: the symbols are multi-byte
    std::size_t chars = 0;
    for (unsigned char ch : expr) chars += (ch & 0xC0) != 0x80;
    std::printf("%-6s %s%*s %-10s %12.4f %12.4f %6zu/%-3zu %10.2e\n", bits.c_str(), expr.c_str(),
                static_cast<int>(chars < 22 ? 22 - chars : 0), "", desired.empty() ? "-" : desired.c_str(),
                c.returns.optimal_mean_return, c.returns.mean_return, c.returns.optimal_starts, domain.state_count(), c.max_abs_error);
    all_good += c.optimal_everywhere(domain.state_count());
  }
  std::printf("\n%d of %zu composed tasks act optimally from every start.\n", all_good, tasks.size());
  return all_good == static_cast<int>(tasks.size()) ? kOk : kRuntimeFailure;
}

}  // namespace

void register_demo(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string task_class;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("demo", "compose every task of a small map zero-shot (default: Four Rooms, both classes)");
  args->map.add_to(*cmd, false);
  cmd->add_option("--class", args->task_class, "dsp or discounted (default: both)")->check(CLI::IsMember({"dsp", "discounted"}));
  cmd->callback([&run, args] {
    run = [args] {
      const GridMap map = args->map.given() ? args->map.load() : load_shipped_map("four-rooms");
      if (map.goals.size() > 8) throw UsageError("demo lists every task, so it takes maps with at most 8 goals; use 'table' or 'verify' for " + map.name);
      int rc = kOk;
      for (TaskClass c : {TaskClass::Dsp, TaskClass::Discounted})
        if (args->task_class.empty() || args->task_class == class_name(c)) rc = std::max(rc, demo(map, c));
      return rc;
    };
  });
}

}  // namespace ta::cli
