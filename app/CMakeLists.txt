# checks shared by the command lines of the CLI and the app
add_library(taskalgebra_options INTERFACE)
target_include_directories(taskalgebra_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/options)
target_link_libraries(taskalgebra_options INTERFACE CLI11::CLI11)
add_subdirectory(worker)
add_subdirectory(gui)
add_subdirectory(cli)
