# The engine: domains, tasks, the expression language, EVFs, solvers. Standard library and Eigen only.
add_library(taskalgebra_core STATIC
  support/asset_dir.cpp
  support/file_access.cpp
  support/goal_set.cpp
  problem/domain.cpp
  problem/grid_env.cpp
  problem/grid_map.cpp
  problem/map_catalog.cpp
  problem/map_text.cpp
  problem/task.cpp
  problem/task_family.cpp
  algebra/expr_lexer.cpp
  algebra/minimise.cpp
  algebra/poset_examples.cpp
  algebra/solvable.cpp
  algebra/task_expr.cpp
  algebra/task_lattice.cpp
  evf/evf.cpp
  evf/evf_algebra.cpp
  evf/evf_kernels.cpp
  evf/exact_solver.cpp
  evf/law_check.cpp
  evf/rollouts.cpp
  evf/verify.cpp
  learn/learning.cpp
  learn/learning_run.cpp
  learn/model_learner.cpp
  learn/tabular_learner.cpp
  experiments/experiments.cpp
  experiments/scenarios.cpp
  temporal/agents.cpp
  temporal/automaton.cpp
  temporal/formula.cpp
  temporal/game_temporal.cpp
  temporal/product.cpp
  temporal/relaxed_temporal.cpp
  temporal/temporal_report.cpp
  game/board.cpp
  game/game_env.cpp
  game/game_oracle.cpp
  game/objects.cpp
  game/sprites.cpp
  nn/layers.cpp
  nn/matrix_product.cpp
  nn/network.cpp
  nn/optim.cpp
  nn/threads.cpp
  dqn/dqn_eval.cpp
  dqn/dqn_training.cpp
  dqn/exact_composition.cpp
  dqn/extended_dqn.cpp
  dqn/game_inputs.cpp
  dqn/game_values.cpp
  dqn/network_algebra.cpp
  dqn/network_probe.cpp
  dqn/network_set.cpp
  dqn/replay.cpp
)
# The networks' matrix products, on OpenMP threads (nn/threads.hpp) and, by default, for the
# host's vector units. Only these files see Eigen (its types change their alignment with the
# vector width, so none may cross into a file built for the generic CPU); GCC 12 warns of (maybe)
# uninitialized registers in its own AVX-512 headers.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(nn_sources nn/layers.cpp nn/matrix_product.cpp nn/network.cpp nn/optim.cpp nn/threads.cpp)
set(nn_options ${OpenMP_CXX_FLAGS})
if(TASKALGEBRA_NATIVE)
  list(APPEND nn_options -march=native -Wno-maybe-uninitialized -Wno-uninitialized)
endif()
set_source_files_properties(${nn_sources} PROPERTIES COMPILE_OPTIONS "${nn_options}")
if(TASKALGEBRA_SANITIZE)
  # Eigen's product kernels, instrumented, made every network about 25 times slower and the
  # sanitizer run's tests took 45 minutes; the file checks every size it is given instead
  set_source_files_properties(nn/matrix_product.cpp PROPERTIES COMPILE_OPTIONS "${nn_options};-fno-sanitize=all")
endif()
# one include root: every include names its folder ("problem/grid_map.hpp", "nn/network.hpp")
target_include_directories(taskalgebra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
set_source_files_properties(support/asset_dir.cpp PROPERTIES COMPILE_DEFINITIONS "TASKALGEBRA_ASSET_DIR=\"${TASKALGEBRA_ASSET_DIR}\"")

# File formats that need more than the standard library: saved models (.npz with JSON metadata).
find_package(ZLIB REQUIRED)
add_library(taskalgebra_io STATIC io/npz.cpp io/evf_file.cpp io/model_set.cpp io/network_file.cpp io/network_set_file.cpp)
target_link_libraries(taskalgebra_io PUBLIC taskalgebra_core PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
