# doctest unit tests of the core, and command-line contract tests of taskalgebra-cli.
# A doctest executable runs as one ctest test per source file (doctest's --source-file filter),
# so `ctest -j` spreads its files over the cores.
function(add_doctest_shards target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LAUNCHER" ${ARGN})
  foreach(source ${ARG_SOURCES})
    get_filename_component(stem ${source} NAME_WE)
    add_test(NAME ${target}/${stem} COMMAND ${ARG_LAUNCHER} $<TARGET_FILE:${target}> --source-file=*/${source})
    list(APPEND shards ${target}/${stem})
  endforeach()
  set(${target}_shards ${shards} PARENT_SCOPE)
endfunction()

set(core_test_sources
  test_task_lattice.cpp
  test_posets.cpp
  test_dqn.cpp
  test_network_meta.cpp
  test_dqn_targets.cpp
  test_network_algebra.cpp
  test_exact_composition.cpp
  test_shipped_networks.cpp
  test_env.cpp
  test_evf_algebra.cpp
  test_expr.cpp
  test_file_access.cpp
  test_game.cpp
  test_law_check.cpp
  test_learners.cpp
  test_map.cpp
  test_model_file.cpp
  test_nn.cpp
  test_nn_kernels.cpp
  test_solver.cpp
  test_task_algebra.cpp
  test_temporal.cpp
  test_temporal_agents.cpp
  test_temporal_game.cpp
)
add_executable(core_tests main.cpp ${core_test_sources})
target_link_libraries(core_tests PRIVATE taskalgebra_core taskalgebra_io doctest::doctest nlohmann_json::nlohmann_json)
target_precompile_headers(core_tests PRIVATE <doctest/doctest.h>)
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)  # doctest's main, built once
add_doctest_shards(core_tests SOURCES ${core_test_sources})
set_tests_properties(${core_tests_shards} PROPERTIES ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

# figures, through OSMesa: their own executable (no libGL anywhere near it)
add_executable(figure_tests test_figures.cpp test_temporal_figures.cpp)
target_link_libraries(figure_tests PRIVATE taskalgebra_headless taskalgebra_figures doctest::doctest)
add_test(NAME figure_tests COMMAND figure_tests)
set_tests_properties(figure_tests PROPERTIES ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

# every figure byte for byte the same from two processes
add_test(NAME figures_reproducible COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures_reproducible.sh $<TARGET_FILE:taskalgebra-cli>)
set_tests_properties(figures_reproducible PROPERTIES LABELS "contract;pixels" TIMEOUT 600 ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

# scripts/run runs what scripts/build built ($BUILD_DIR), with stand-ins for both
add_test(NAME scripts_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts_contract.sh)
set_tests_properties(scripts_contract PROPERTIES LABELS contract TIMEOUT 60)

# the kernel variants' objects share no symbol another variant could replace (the one-definition rule)
foreach(variant ${TASKALGEBRA_KERNEL_VARIANTS})
  add_test(NAME kernel_symbols_${variant} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernel_symbols.sh ${variant} $<TARGET_OBJECTS:nn_kernels_${variant}> COMMAND_EXPAND_LISTS)
  set_tests_properties(kernel_symbols_${variant} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

# on a CPU without AVX-512 (valgrind's: it emulates none) the avx2 variant runs and no instruction of
# the avx512 one is reached, the dispatch's own set-up included (valgrind stops at any it lacks)
find_program(VALGRIND valgrind)
if(VALGRIND AND "avx512" IN_LIST TASKALGEBRA_KERNEL_VARIANTS AND NOT TASKALGEBRA_SANITIZE AND NOT TASKALGEBRA_TSAN)
  add_test(NAME kernels_without_avx512 COMMAND ${VALGRIND} -q $<TARGET_FILE:core_tests> "--test-case=kernel variants*,*1 x 1 convolution*")
  set_tests_properties(kernels_without_avx512 PROPERTIES LABELS unit TIMEOUT 300)
endif()

# the code's shape: includes one way (render/ never learns), no file over 400 lines, no function over 80
add_test(NAME structure COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/structure.py ${CMAKE_SOURCE_DIR})

add_test(NAME cli_contract
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:taskalgebra-cli> ${CMAKE_CURRENT_SOURCE_DIR}/data)
# bad input through the CLI and the app's command line: clear refusals, no crash, hang or blow-up
add_test(NAME hostile_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.sh $<TARGET_FILE:taskalgebra-cli> $<TARGET_FILE:taskalgebra> ${CMAKE_CURRENT_SOURCE_DIR}/data)

# the worker thread and its snapshot handoff (CI also runs it under ThreadSanitizer)
add_executable(worker_tests test_worker.cpp)
target_link_libraries(worker_tests PRIVATE taskalgebra_worker doctest::doctest)
add_test(NAME worker_tests COMMAND worker_tests)
set_tests_properties(worker_tests PROPERTIES ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

# the desktop app in a real window: needs a display, so ctest runs it under xvfb-run, one
# X server per file of tests; Mesa's llvmpipe on one thread, as ctest -j gives each test a core
set(app_test_sources test_app.cpp test_app_every_view.cpp test_app_files.cpp test_app_game.cpp test_app_present.cpp test_app_temporal.cpp test_app_training.cpp test_app_ui.cpp test_layout_file.cpp)
add_executable(app_tests main.cpp ${app_test_sources} test_paths.cpp)
target_link_libraries(app_tests PRIVATE taskalgebra_platform doctest::doctest)
# the one file that knows where the data and the CLI are (moving the tree recompiles it alone)
set_source_files_properties(test_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "TASKALGEBRA_TEST_DATA=\"${CMAKE_CURRENT_SOURCE_DIR}/data\";TASKALGEBRA_CLI=\"$<TARGET_FILE:taskalgebra-cli>\"")
add_dependencies(app_tests taskalgebra-cli)  # models learned by the CLI are loaded by the app
set(app_environment "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR};LP_NUM_THREADS=1")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  set(xvfb ${XVFB_RUN} -a -s "-screen 0 1600x1000x24")
  add_doctest_shards(app_tests SOURCES ${app_test_sources} LAUNCHER ${xvfb})
  add_test(NAME app_contract COMMAND ${xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/app_contract.sh $<TARGET_FILE:taskalgebra> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # the app's --export and `render` draw with one builder: the same PNG within 1% of pixels
  add_test(NAME app_export_matches_render COMMAND ${xvfb}
           ${CMAKE_CURRENT_SOURCE_DIR}/export_matches_render.sh $<TARGET_FILE:taskalgebra> $<TARGET_FILE:taskalgebra-cli>)
  # the real event loop, no input: finished work is drawn when it finishes (a worker wakes the window)
  add_test(NAME app_wakes COMMAND ${xvfb} ${CMAKE_CURRENT_SOURCE_DIR}/app_wakes.sh $<TARGET_FILE:taskalgebra>)
  set_tests_properties(${app_tests_shards} app_contract app_export_matches_render app_wakes PROPERTIES ENVIRONMENT "${app_environment}")
else()
  add_test(NAME app_tests COMMAND sh -c "echo 'xvfb-run is missing: scripts/install-deps installs it' >&2; exit 1")
  set(app_tests_shards app_tests)
endif()

# every test has a time limit and a label: `ctest -L unit` runs the quick ones (-L app, -L contract);
# `pixels` marks the tests that compare what is drawn, which the sanitizer run leaves out (the
# code they run is in app_tests and figure_tests too)
set_tests_properties(${core_tests_shards} figure_tests worker_tests structure PROPERTIES LABELS unit TIMEOUT 600)
# the sanitizer run's long tests (Eigen's product kernels uninstrumented, core/CMakeLists.txt):
# the limits leave room for a busy machine (the whole CI has its own)
set_tests_properties(${core_tests_shards} PROPERTIES TIMEOUT 1200)
set_tests_properties(cli_contract PROPERTIES LABELS contract TIMEOUT 2400)
set_tests_properties(${app_tests_shards} PROPERTIES LABELS app TIMEOUT 1800)
if(XVFB_RUN)
  set_tests_properties(app_tests/test_app_every_view PROPERTIES LABELS "app;pixels")
  set_tests_properties(app_contract PROPERTIES LABELS "app;contract" TIMEOUT 600)
  set_tests_properties(app_wakes PROPERTIES LABELS "app;contract" TIMEOUT 1200)
  set_tests_properties(app_export_matches_render PROPERTIES LABELS "app;contract;pixels" TIMEOUT 600)
endif()

# docs/cli.md is what the programs' --help prints today
add_test(NAME cli_reference COMMAND ${CMAKE_SOURCE_DIR}/scripts/cli-reference $<TARGET_FILE:taskalgebra-cli> $<TARGET_FILE:taskalgebra>
         --check ${CMAKE_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli_reference PROPERTIES LABELS contract TIMEOUT 120)

# the longest tests start first (ctest runs higher COST first; a fresh build directory has no
# timings of its own), so no long test runs alone at the end while the other core waits: the
# seconds each took in the sanitizer run
if(XVFB_RUN)
  set_tests_properties(app_tests/test_app_game PROPERTIES COST 185)
endif()
set_tests_properties(core_tests/test_dqn PROPERTIES COST 178)
set_tests_properties(cli_contract PROPERTIES COST 114)
set_tests_properties(core_tests/test_shipped_networks PROPERTIES COST 100)
set_tests_properties(core_tests/test_game PROPERTIES COST 77)
set_tests_properties(core_tests/test_exact_composition PROPERTIES COST 67)
set_tests_properties(figure_tests PROPERTIES COST 53)
