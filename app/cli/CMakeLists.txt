# The headless command-line tool: one file per subcommand over the core library.
add_executable(taskalgebra-cli
  main.cpp
  cli_common.cpp
  cmd_bench.cpp
  cmd_bench_dqn.cpp
  cmd_bench_temporal.cpp
  cmd_dqn_eval.cpp
  game_args.cpp
  cmd_demo.cpp
  cmd_dqn.cpp
  cmd_compose.cpp
  cmd_experiment.cpp
  cmd_figures.cpp
  cmd_game.cpp
  cmd_render.cpp
  render_game.cpp
  cmd_learn.cpp
  cmd_parse.cpp
  cmd_table.cpp
  cmd_temporal.cpp
  cmd_verify.cpp
)
# core, io, render and headless only: the app's benchmarks run as taskalgebra-bench-app
target_link_libraries(taskalgebra-cli PRIVATE taskalgebra_core taskalgebra_io taskalgebra_headless taskalgebra_figures taskalgebra_options nlohmann_json::nlohmann_json)
# the one file that knows where the app's benchmark executable is
set_source_files_properties(cmd_bench.cpp PROPERTIES COMPILE_DEFINITIONS "TASKALGEBRA_BENCH_APP=\"$<TARGET_FILE:taskalgebra-bench-app>\"")
# every subcommand registers its options with CLI11, and many speak JSON: both parsed once
target_precompile_headers(taskalgebra-cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
# GCC 12 at -O3 sees a false overflow in std::string's memcpy in this file when the headers come first
set_source_files_properties(cmd_table.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
add_dependencies(taskalgebra-cli taskalgebra-bench-app)
taskalgebra_light_under_sanitizers(taskalgebra-cli)
