// table: the Boolean table of the generators and every task they generate (thesis Fig. 3.6a).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algebra/task_lattice.hpp"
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

struct TableArgs {
  MapOptions map;
  bool json = false;
  bool unicode = false;
  std::size_t max_log2 = 12;
};

// What both outputs show: the generators, their goal bits and (when few enough) every task.
struct Table {
  GridMap map;
  MapGenerators gens;
  bool listed = false;
  std::vector<GeneratedTask> tasks;
  Notation notation = Notation::Ascii;
};

void print_json(const Table& t) {
  const GridMap& map = t.map;
  const TaskLattice& lattice = t.gens.lattice;
  const auto& names = lattice.bases().names;
  nlohmann::ordered_json j;
  j["map"] = map.name;
  j["generators"] = names;
  j["generators_from"] = t.gens.from_map ? "map" : "boolean-table";
  j["goals"] = nlohmann::json::array();
  for (std::size_t g = 0; g < map.goals.size(); ++g) {
    nlohmann::ordered_json row;
    row["goal"] = map.goal_label(g);
    row["cell"] = {map.goals[g].row, map.goals[g].col};
    std::vector<int> bits;
    for (int b = 0; b < lattice.k(); ++b) bits.push_back(static_cast<int>(lattice.code(g) >> b & 1U));
    row["bits"] = bits;
    j["goals"].push_back(row);
  }
  j["task_count_log2"] = lattice.log2_task_count();
  j["tasks_listed"] = t.listed;
  j["tasks"] = nlohmann::json::array();
  for (const auto& task : t.tasks) {
    nlohmann::ordered_json row;
    row["expression"] = print_expr(task.expression.expr, names, t.notation);
    row["goals"] = nlohmann::json::array();
    for (auto g : task.goals.members()) row["goals"].push_back(map.goal_label(g));
    row["bits"] = bits_of(task.goals);
    row["minimal"] = task.expression.method;
    row["exact"] = task.expression.exact;
    j["tasks"].push_back(row);
  }
  if (t.listed) j["covers"] = lattice.covers(t.tasks);
  std::cout << j.dump() << "\n";
}

void print_text(const Table& t) {
  const GridMap& map = t.map;
  const TaskLattice& lattice = t.gens.lattice;
  const auto& names = lattice.bases().names;
  const std::size_t n = map.goals.size();
  std::cout << "map " << map.name << ": " << n << " goals, generators "
            << (t.gens.from_map ? "(the map's named tasks)" : "(from the well order of the goals)") << "\n\n";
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
  if (!t.listed) {
    std::cout << ", too many to list (raise --max-log2 up to 16)\n";
    return;
  }
  std::cout << ":\n\n" << std::setw(static_cast<int>(std::max<std::size_t>(6, n + 2))) << "goals" << "expression\n";
  for (const auto& task : t.tasks) {
    std::cout << std::setw(static_cast<int>(std::max<std::size_t>(6, n + 2))) << bits_of(task.goals)
              << print_expr(task.expression.expr, names, t.notation) << "   {" << goal_list(map, task.goals) << "}"
              << (task.expression.exact ? "" : "   (not proven minimal)") << "\n";
  }
}

}  // namespace

void register_table(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<TableArgs>();
  auto* cmd = app.add_subcommand("table",
      "the Boolean table of the generators (the map's named tasks when they separate every goal, else the "
      "Boolean-table ones) and the minimal expression and goal set of every task they generate");
  args->map.add_to(*cmd, true);
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->add_flag("--unicode", args->unicode, "expressions with ∨ ∧ ¬ ⊻");
  // 2^16 tasks print about 27 MB of text and hold about 300 MB while listed; 2^20 needed 5 GB
  cmd->add_option("--max-log2", args->max_log2, "list the tasks only when there are at most 2^N of them (N at most 16)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{16}))->capture_default_str();
  cmd->callback([&run, args] {
    run = [args] {
      GridMap map = args->map.load();
      MapGenerators gens = map_generators(map);
      Table t{std::move(map), std::move(gens), false, {}, args->unicode ? Notation::Unicode : Notation::Ascii};
      t.listed = t.gens.lattice.log2_task_count() <= args->max_log2;
      if (t.listed) t.tasks = t.gens.lattice.enumerate(args->max_log2);
      if (args->json) print_json(t);
      else print_text(t);
      return kOk;
    };
  });
}

}  // namespace ta::cli
