# The engine: domains, tasks, the expression language, EVFs, solvers. Standard library only, and
# Eigen inside the network kernels.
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
  nn/kernels.cpp
  nn/conv2d.cpp
  nn/layers.cpp
  nn/matrix_product.cpp
  nn/direct_conv.cpp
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
# The networks' arithmetic (nn/kernels/), built once per x86-64 level and picked at run time for
# the CPU (nn/kernels.cpp): generic (SSE2), avx2 (x86-64-v3: AVX2, FMA) and avx512 (x86-64-v4).
# Each build keeps its symbols in its own namespaces (nn/kernels/variant.hpp; tests/kernel_symbols.sh
# checks the objects). Eigen appears nowhere else in the project.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(nn_kernel_variants generic)
set(nn_kernel_options_generic "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  list(APPEND nn_kernel_variants avx2 avx512)
  set(nn_kernel_options_avx2 -march=x86-64-v3)
  # GCC 12 warns of (maybe) uninitialized registers in its own AVX-512 headers
  set(nn_kernel_options_avx512 -march=x86-64-v4 -Wno-maybe-uninitialized -Wno-uninitialized)
  set_source_files_properties(nn/kernels.cpp PROPERTIES COMPILE_DEFINITIONS TASKALGEBRA_X86_VARIANTS)
endif()
if(TASKALGEBRA_SANITIZE)
  # Eigen's product kernels, instrumented, made every network about 25 times slower and the
  # sanitizer run's tests took 45 minutes; nn/matrix_product.cpp checks every size they are given
  set_source_files_properties(nn/kernels/products.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=all)
endif()
if(TASKALGEBRA_ONEDNN)
  find_package(dnnl 2.6 CONFIG REQUIRED)
  target_link_libraries(taskalgebra_core PRIVATE DNNL::dnnl)
  set_source_files_properties(nn/direct_conv.cpp PROPERTIES COMPILE_DEFINITIONS TASKALGEBRA_ONEDNN)
endif()
foreach(variant ${nn_kernel_variants})
  add_library(nn_kernels_${variant} OBJECT nn/kernels/products.cpp nn/kernels/loops.cpp)
  if(TASKALGEBRA_ONEDNN)
    target_compile_definitions(nn_kernels_${variant} PRIVATE TASKALGEBRA_ONEDNN)
    target_link_libraries(nn_kernels_${variant} PRIVATE DNNL::dnnl)
  endif()
  target_compile_definitions(nn_kernels_${variant} PRIVATE TASKALGEBRA_KERNELS=${variant})
  target_compile_options(nn_kernels_${variant} PRIVATE ${nn_kernel_options_${variant}})
  target_include_directories(nn_kernels_${variant} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(nn_kernels_${variant} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
  target_sources(taskalgebra_core PRIVATE $<TARGET_OBJECTS:nn_kernels_${variant}>)
endforeach()
set(TASKALGEBRA_KERNEL_VARIANTS ${nn_kernel_variants} PARENT_SCOPE)
set_source_files_properties(nn/threads.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
# one include root: every include names its folder ("problem/grid_map.hpp", "nn/network.hpp")
target_include_directories(taskalgebra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_core PRIVATE OpenMP::OpenMP_CXX)
set_source_files_properties(support/asset_dir.cpp PROPERTIES COMPILE_DEFINITIONS "TASKALGEBRA_ASSET_DIR=\"${TASKALGEBRA_ASSET_DIR}\"")

# File formats that need more than the standard library: saved models (.npz with JSON metadata).
find_package(ZLIB REQUIRED)
add_library(taskalgebra_io STATIC io/npz.cpp io/evf_file.cpp io/model_set.cpp io/network_file.cpp io/network_set_file.cpp)
target_link_libraries(taskalgebra_io PUBLIC taskalgebra_core PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
