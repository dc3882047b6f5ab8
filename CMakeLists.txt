cmake_minimum_required(VERSION 3.18)
project(formation_sim VERSION 0.1.0 LANGUAGES C CXX)  # C: CMake's FindHDF5 compiles a C test

# On its own, or inside another project (add_subdirectory): the tests, the benchmarks and the
# install rules default to on only on its own.
set(formation_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(formation_top_level ON)
endif()
option(FORMATION_BUILD_TESTS "Build the GoogleTest suite" ${formation_top_level})
option(FORMATION_WERROR "Treat compiler warnings as errors" OFF)
option(FORMATION_BUILD_BENCH "Build apps/formation-bench (needs Google Benchmark)" ${formation_top_level})
option(FORMATION_INSTALL "Install rules and the CMake package (docs/library.md)" ${formation_top_level})
option(FORMATION_CCACHE "Compile through ccache when it is installed" ${formation_top_level})

if(formation_top_level AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # a parent project chooses its own
endif()

# A compiler cache for the second build folder (the sanitizer build) and fresh clones in other
# folders; CCACHE_BASEDIR makes the paths under this tree relative. The objects are the same.
if(FORMATION_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FORMATION_CCACHE_PROGRAM ccache)
  if(FORMATION_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
        ${FORMATION_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_C_COMPILER_LAUNCHER})
  endif()
endif()

# Dependencies, Debian's packages through their CMake targets (shared libraries):
# Eigen3::Eigen, NLopt::nlopt, yaml-cpp, hdf5::hdf5 (CMake's FindHDF5), CLI11::CLI11 and
# nlohmann_json::nlohmann_json (the CLI's --json output).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The version string gets the git commit of this project's own checkout (`formation-sim
# --version`, the result file's provenance; docs/result-format.md).
set(FORMATION_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE FORMATION_GIT_COMMIT
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

# Warning flags of every target of ours.
add_library(formation_warnings INTERFACE)
target_compile_options(formation_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${FORMATION_WERROR}>:-Werror>)

include(cmake/sanitize.cmake)           # FORMATION_SANITIZE, FORMATION_FUZZ
include(cmake/formation_library.cmake)  # formation_add_library(): one library of src/

# Layering (lower never includes higher):
#   model < reference < qp < mpc < scenario < sim < io < analysis < apps
add_subdirectory(src/model)
add_subdirectory(src/reference)
add_subdirectory(src/qp)
add_subdirectory(src/mpc)
add_subdirectory(src/scenario)
add_subdirectory(src/sim)
add_subdirectory(src/io)
add_subdirectory(src/analysis)
add_subdirectory(apps/formation-sim)
include(cmake/formation_install.cmake)  # formation::formation, install rules, package config

# The benchmarks (Google Benchmark; docs/performance.md), skipped when it is not installed.
find_package(benchmark QUIET)
if(benchmark_FOUND AND FORMATION_BUILD_BENCH)
  add_subdirectory(apps/formation-bench)
endif()

if(FORMATION_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(FORMATION_FUZZ)
  add_subdirectory(fuzz)
endif()
