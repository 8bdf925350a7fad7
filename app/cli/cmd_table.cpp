// table: the Boolean table of the generators and every task they generate (thesis Fig. 3.6a).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "task_lattice.hpp"
#include "cli_common.hpp"

namespace ta::cli {

namespace {

std::string goal_list(const GridMap& map, const GoalSet& s) {
  std::string out;
  for (auto g : s.members()) out += (out.empty() ? "" : " ") + map.goal_label(g);
  return out.empty() ? "-" : out;
}

// One character per goal, in the well order: '1' desired, '0' not.
std::string bits_of(const GoalSet& s) {
  std::string out;
  for (std::size_t g = 0; g < s.universe(); ++g) out += s.contains(g) ? '1' : '0';
  return out;
}

}  // namespace

void register_table(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    bool json = false;
    bool unicode = false;
    std::size_t max_log2 = 12;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("table",
      "the Boolean table of the generators (the map's named tasks when they separate every goal, else the "
      "Boolean-table ones) and the minimal expression and goal set of every task they generate");
  args->map.add_to(*cmd, true);
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->add_flag("--unicode", args->unicode, "expressions with ∨ ∧ ¬ ⊻");
  cmd->add_option("--max-log2", args->max_log2, "list the tasks only when there are at most 2^N of them")
      ->check(CLI::Range(std::size_t{0}, std::size_t{20}))->capture_default_str();
  cmd->callback([&run, args] {
    run = [args] {
      const GridMap map = args->map.load();
      const std::size_t n = map.goals.size();
      const MapGenerators gens = map_generators(map);
      const TaskLattice& lattice = gens.lattice;
      const bool from_map = gens.from_map;
      const auto& names = lattice.bases().names;
      const bool listed = lattice.log2_task_count() <= args->max_log2;
      std::vector<GeneratedTask> tasks;
      if (listed) tasks = lattice.enumerate(args->max_log2);
      const Notation notation = args->unicode ? Notation::Unicode : Notation::Ascii;

      if (args->json) {
        nlohmann::ordered_json j;
        j["map"] = map.name;
        j["generators"] = names;
        j["generators_from"] = from_map ? "map" : "boolean-table";
        j["goals"] = nlohmann::json::array();
        for (std::size_t g = 0; g < n; ++g) {
          nlohmann::ordered_json row;
          row["goal"] = map.goal_label(g);
          row["cell"] = {map.goals[g].row, map.goals[g].col};
          std::vector<int> bits;
          for (int b = 0; b < lattice.k(); ++b) bits.push_back(static_cast<int>(lattice.code(g) >> b & 1U));
          row["bits"] = bits;
          j["goals"].push_back(row);
        }
        j["task_count_log2"] = lattice.log2_task_count();
        j["tasks_listed"] = listed;
        j["tasks"] = nlohmann::json::array();
        for (const auto& t : tasks) {
          nlohmann::ordered_json row;
          row["expression"] = print_expr(t.expression.expr, names, notation);
          row["goals"] = nlohmann::json::array();
          for (auto g : t.goals.members()) row["goals"].push_back(map.goal_label(g));
          row["bits"] = bits_of(t.goals);
          row["minimal"] = t.expression.method;
          row["exact"] = t.expression.exact;
          j["tasks"].push_back(row);
        }
        if (listed) j["covers"] = lattice.covers(tasks);
        std::cout << j.dump() << "\n";
        return kOk;
      }

      std::cout << "map " << map.name << ": " << n << " goals, generators "
                << (from_map ? "(the map's named tasks)" : "(from the well order of the goals)") << "\n\n";
      std::cout << std::left << std::setw(10) << "goal" << std::setw(9) << "cell";
      for (const auto& name : names) std::cout << std::setw(static_cast<int>(std::max<std::size_t>(4, name.size() + 2))) << name;
      std::cout << "\n";
      for (std::size_t g = 0; g < n; ++g) {
        std::ostringstream cell;
        cell << "(" << map.goals[g].row << "," << map.goals[g].col << ")";
        std::cout << std::setw(10) << map.goal_label(g) << std::setw(9) << cell.str();
        for (int b = 0; b < lattice.k(); ++b)
          std::cout << std::setw(static_cast<int>(std::max<std::size_t>(4, names[static_cast<std::size_t>(b)].size() + 2))) << (lattice.code(g) >> b & 1U);
        std::cout << "\n";
      }
      std::cout << "\n" << "they generate 2^" << lattice.log2_task_count() << " tasks";
      if (!listed) {
        std::cout << ", too many to list (raise --max-log2 up to 20)\n";
        return kOk;
      }
      std::cout << ":\n\n" << std::setw(static_cast<int>(std::max<std::size_t>(6, n + 2))) << "goals" << "expression\n";
      for (const auto& t : tasks) {
        std::cout << std::setw(static_cast<int>(std::max<std::size_t>(6, n + 2))) << bits_of(t.goals)
                  << print_expr(t.expression.expr, names, notation) << "   {" << goal_list(map, t.goals) << "}"
                  << (t.expression.exact ? "" : "   (not proven minimal)") << "\n";
      }
      return kOk;
    };
  });
}

}  // namespace ta::cli
