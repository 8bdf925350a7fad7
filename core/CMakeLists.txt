# The engine: domains, tasks, the expression language, EVFs, solvers. Standard library and Eigen only.
add_library(taskalgebra_core STATIC
  asset_dir.cpp
  task_lattice.cpp
  domain.cpp
  rollouts.cpp
  scenarios.cpp
  solvable.cpp
  evf.cpp
  evf_algebra.cpp
  evf_kernels.cpp
  file_access.cpp
  exact_solver.cpp
  experiments.cpp
  goal_set.cpp
  grid_env.cpp
  grid_map.cpp
  learning.cpp
  learning_run.cpp
  law_check.cpp
  map_catalog.cpp
  map_text.cpp
  minimise.cpp
  model_learner.cpp
  task.cpp
  task_expr.cpp
  tabular_learner.cpp
  task_family.cpp
  poset_examples.cpp
  verify.cpp
  dqn/dqn_eval.cpp
  dqn/exact_composition.cpp
  dqn/dqn_training.cpp
  dqn/network_probe.cpp
  dqn/game_values.cpp
  dqn/network_algebra.cpp
  dqn/network_set.cpp
  dqn/extended_dqn.cpp
  dqn/replay.cpp
  dqn/game_inputs.cpp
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
target_include_directories(taskalgebra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/game ${CMAKE_CURRENT_SOURCE_DIR}/nn ${CMAKE_CURRENT_SOURCE_DIR}/dqn)
target_link_libraries(taskalgebra_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
set_source_files_properties(asset_dir.cpp PROPERTIES COMPILE_DEFINITIONS "TASKALGEBRA_ASSET_DIR=\"${TASKALGEBRA_ASSET_DIR}\"")

# File formats that need more than the standard library: saved models (.npz with JSON metadata).
find_package(ZLIB REQUIRED)
add_library(taskalgebra_io STATIC io/npz.cpp io/evf_file.cpp io/model_set.cpp io/network_file.cpp io/network_set_file.cpp)
target_include_directories(taskalgebra_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(taskalgebra_io PUBLIC taskalgebra_core PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
