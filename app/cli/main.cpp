// taskalgebra-cli: the headless front end. Exit codes: 0 success, 1 runtime failure,
// 2 usage or input error (with a message on stderr naming the problem).
#include <iostream>

#include "cli_common.hpp"
#include "finite_options.hpp"

int main(int argc, char** argv) {
  using namespace ta::cli;
  CLI::App app{"taskalgebra-cli: Boolean task algebra for reinforcement learning (headless tools)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  std::function<int()> run;
  register_verify(app, run);
  register_table(app, run);
  register_parse(app, run);
  register_bench(app, run);
  register_demo(app, run);
  register_experiment(app, run);
  register_learn(app, run);
  register_compose(app, run);
  register_figures(app, run);
  register_render(app, run);
  register_game(app, run);
  register_dqn(app, run);
  register_temporal(app, run);
  ta::options::require_plain_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n(run with --help for usage)\n";
    return kUsage;
  }
  return guarded(run);
}
