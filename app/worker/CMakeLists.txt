# The app's model without any window: worlds, the worker thread and its jobs.
find_package(Threads REQUIRED)
add_library(taskalgebra_worker STATIC world.cpp worker.cpp jobs.cpp network_job.cpp)
target_include_directories(taskalgebra_worker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(taskalgebra_worker PUBLIC taskalgebra_core Threads::Threads)
