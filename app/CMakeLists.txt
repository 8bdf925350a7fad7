add_subdirectory(figures)
add_subdirectory(worker)
add_subdirectory(gui)
add_subdirectory(cli)
