cmake_minimum_required(VERSION 3.25)
project(taskalgebra VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: the solvers and benchmarks are the point.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TASKALGEBRA_WERROR "Treat warnings as errors" OFF)
option(TASKALGEBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TASKALGEBRA_TSAN "Build with ThreadSanitizer (for the worker tests)" OFF)
include(scripts/ccache.cmake)
option(TASKALGEBRA_ONEDNN "The networks' float32 matrix products through oneDNN's sgemm (libdnnl-dev; OFF: Eigen's)" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 at -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(TASKALGEBRA_WERROR)
  add_compile_options(-Werror)
endif()
# -g1: line tables are all a sanitizer's report needs, and full debug info cost a fifth of the build
if(TASKALGEBRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Under the sanitizers, the code that only reads options and prints (the command lines' own files,
# the app's main and frame benchmark) builds at -O0: instrumented the same, it compiled in half the
# time (CLI11's and JSON's inline code is generated again in every such file)
function(taskalgebra_light_under_sanitizers target)
  if(TASKALGEBRA_SANITIZE)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

if(TASKALGEBRA_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(doctest REQUIRED)

# Shipped maps are found next to the sources unless TASKALGEBRA_ASSETS says otherwise.
set(TASKALGEBRA_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
