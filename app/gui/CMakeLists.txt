# The desktop app. taskalgebra_gui holds the UI (ImGui and render/ only, no GL), so the frame
# benchmark and the tests can drive it; the executable adds GLFW and OpenGL 3.
add_library(taskalgebra_gui STATIC app.cpp app_dialogs.cpp app_menus.cpp compose_panel.cpp documents_folder.cpp domain_panel.cpp figure_area.cpp file_browser.cpp
            game_app_views.cpp game_content.cpp game_document.cpp game_figure_data.cpp game_figure_worker.cpp game_panels.cpp layout_file.cpp map_content.cpp
            map_content_compose.cpp map_document.cpp temporal_job.cpp map_document_files.cpp open_documents.cpp tasks_panel.cpp trajectory_player.cpp view_panel.cpp view_tabs.cpp views.cpp)
target_include_directories(taskalgebra_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_gui PUBLIC taskalgebra_worker taskalgebra_figures taskalgebra_io)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED)
add_library(taskalgebra_platform STATIC platform.cpp)
target_include_directories(taskalgebra_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_platform PUBLIC taskalgebra_gui PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})

add_executable(taskalgebra main.cpp)
target_link_libraries(taskalgebra PRIVATE taskalgebra_platform taskalgebra_options)

# the app's frame and training benchmarks, run by `taskalgebra-cli bench` (no window, no GL)
add_executable(taskalgebra-bench-app bench_app.cpp)
target_link_libraries(taskalgebra-bench-app PRIVATE taskalgebra_gui taskalgebra_options nlohmann_json::nlohmann_json)
taskalgebra_light_under_sanitizers(taskalgebra)
taskalgebra_light_under_sanitizers(taskalgebra-bench-app)
