// parse: the canonical form of an expression (with a map, unknown task names are errors).
#include <iostream>

#include "algebra/task_lattice.hpp"
#include "cli_common.hpp"
#include "algebra/task_expr.hpp"

namespace ta::cli {

void register_parse(CLI::App& app, std::function<int()>& run) {
  struct Args {
    MapOptions map;
    std::string expr;
    bool unicode = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("parse", "print the canonical form of a composition expression");
  args->map.add_to(*cmd, false);
  cmd->add_option("EXPR", args->expr, "the expression, e.g. '(T | L) & !(T & L)'")->required();
  cmd->add_flag("--unicode", args->unicode, "print with ∨ ∧ ¬ ⊻");
  cmd->callback([&run, args] {
    run = [args] {
      std::vector<std::string> names;
      TaskExpr e;
      if (args->map.given()) {
        const GridMap map = args->map.load();
        for (const auto& t : map.tasks) names.push_back(t.name);
        e = parse_expr(args->expr, names);
      } else {
        e = parse_expr_open(args->expr, names);
      }
      std::cout << print_expr(e, names, args->unicode ? Notation::Unicode : Notation::Ascii) << "\n";
      return kOk;
    };
  });
}

}  // namespace ta::cli
