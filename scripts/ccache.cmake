# Compiles through ccache when it is installed (scripts/install-deps installs it), with settings
# that let a fresh clone anywhere on the machine reuse the cache of an earlier one: paths relative
# to the source tree, the build directory left out of the hash, precompiled headers allowed.
option(TASKALGEBRA_CCACHE "Compile through ccache when it is installed" ON)
find_program(TASKALGEBRA_CCACHE_PROGRAM ccache)
if(TASKALGEBRA_CCACHE AND TASKALGEBRA_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  get_filename_component(_ccache_base "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
  set(CMAKE_CXX_COMPILER_LAUNCHER env
      "CCACHE_BASEDIR=${_ccache_base}" CCACHE_NOHASHDIR=true
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${TASKALGEBRA_CCACHE_PROGRAM})
endif()
