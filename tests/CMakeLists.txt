# doctest unit tests of the core, and command-line contract tests of taskalgebra-cli.
add_executable(core_tests
  main.cpp
  test_task_lattice.cpp
  test_posets.cpp
  test_dqn.cpp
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
  test_solver.cpp
  test_task_algebra.cpp
)
target_link_libraries(core_tests PRIVATE taskalgebra_core taskalgebra_io doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE TASKALGEBRA_ASSET_DIR="${TASKALGEBRA_ASSET_DIR}")

include(${doctest_DIR}/doctest.cmake OPTIONAL RESULT_VARIABLE doctest_cmake)
add_test(NAME core_tests COMMAND core_tests)

# figures, through OSMesa: their own executable (no libGL anywhere near it)
add_executable(figure_tests test_figures.cpp)
target_link_libraries(figure_tests PRIVATE taskalgebra_headless taskalgebra_figures doctest::doctest)
add_test(NAME figure_tests COMMAND figure_tests)
set_tests_properties(figure_tests PROPERTIES ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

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

# the desktop app in a real window: needs a display, so ctest runs it under xvfb-run
add_executable(app_tests test_app.cpp test_app_files.cpp test_app_game.cpp test_app_training.cpp test_app_ui.cpp)
target_link_libraries(app_tests PRIVATE taskalgebra_platform doctest::doctest)
target_compile_definitions(app_tests PRIVATE TASKALGEBRA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" TASKALGEBRA_ASSETS_DIR="${TASKALGEBRA_ASSET_DIR}"
                           TASKALGEBRA_CLI="$<TARGET_FILE:taskalgebra-cli>")
add_dependencies(app_tests taskalgebra-cli)  # models learned by the CLI are loaded by the app
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME app_tests COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:app_tests>)
  add_test(NAME app_contract COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${CMAKE_CURRENT_SOURCE_DIR}/app_contract.sh $<TARGET_FILE:taskalgebra> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME app_every_view COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${CMAKE_CURRENT_SOURCE_DIR}/app_every_view.sh $<TARGET_FILE:taskalgebra>)
  # the app's --export and `render` draw with one builder: the same PNG within 1% of pixels
  add_test(NAME app_export_matches_render COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${CMAKE_CURRENT_SOURCE_DIR}/export_matches_render.sh $<TARGET_FILE:taskalgebra> $<TARGET_FILE:taskalgebra-cli>)
else()
  add_test(NAME app_tests COMMAND sh -c "echo 'xvfb-run is missing: scripts/install-deps installs it' >&2; exit 1")
endif()
set_tests_properties(app_tests PROPERTIES ENVIRONMENT "TASKALGEBRA_ASSETS=${TASKALGEBRA_ASSET_DIR}")

# every test has a time limit and a label: `ctest -L unit` runs the quick ones (-L app, -L contract)
set_tests_properties(core_tests figure_tests worker_tests structure PROPERTIES LABELS unit TIMEOUT 600)
# the sanitizer run's long tests: with Eigen's product kernels uninstrumented (core/CMakeLists.txt)
# core_tests, cli_contract and app_tests took 565, 128 and 323 s in a CI run under ASan (ctest -j2);
# the limits leave room for a busy machine (the whole CI has its own)
set_tests_properties(core_tests PROPERTIES TIMEOUT 2400)
set_tests_properties(cli_contract PROPERTIES LABELS contract TIMEOUT 2400)
set_tests_properties(app_tests PROPERTIES LABELS app TIMEOUT 2400)
if(XVFB_RUN)
  set_tests_properties(app_contract PROPERTIES LABELS "app;contract" TIMEOUT 600)
  set_tests_properties(app_every_view PROPERTIES LABELS app TIMEOUT 1800)
  set_tests_properties(app_export_matches_render PROPERTIES LABELS "app;contract" TIMEOUT 600)
endif()
