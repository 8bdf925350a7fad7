# Figures: pure figure data from core results, and one drawer per figure kind on an ImDrawList.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui stb)
add_library(taskalgebra_render STATIC colormap.cpp draw.cpp draw_game.cpp game_data.cpp gif.cpp draw_automaton.cpp draw_lattice.cpp draw_plots.cpp figure_data.cpp frame.cpp panel_row.cpp png.cpp view_figures.cpp)
target_include_directories(taskalgebra_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(GIF REQUIRED)
target_link_libraries(taskalgebra_render PUBLIC taskalgebra_core PkgConfig::IMGUI PRIVATE GIF::GIF)

# Offscreen rendering through OSMesa, for the headless executable only (libGL must not join it).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(taskalgebra_headless STATIC headless/gl2_draw.cpp headless/offscreen.cpp)
target_include_directories(taskalgebra_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/headless)
target_link_libraries(taskalgebra_headless PUBLIC taskalgebra_render PkgConfig::OSMESA)
