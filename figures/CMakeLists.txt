# The canonical thesis figures: core's scenarios and experiments drawn by render/'s builders.
add_library(taskalgebra_figures STATIC canonical.cpp game_figures.cpp game_task_grids.cpp experiment_figures.cpp experiment_plots.cpp lattice_figures.cpp task_figures.cpp temporal_figures.cpp temporal_views.cpp value_figures.cpp)
target_include_directories(taskalgebra_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_figures PUBLIC taskalgebra_render taskalgebra_io taskalgebra_core)
