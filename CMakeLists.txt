cmake_minimum_required(VERSION 3.18)
project(formation_sim VERSION 0.1.0 LANGUAGES C CXX)

# Built on its own or inside another project (add_subdirectory): the tests, the benchmarks and
# the install rules default to on only on its own.
set(formation_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(formation_top_level ON)
endif()
option(FORMATION_BUILD_TESTS "Build the GoogleTest suite" ${formation_top_level})
option(FORMATION_WERROR "Treat compiler warnings as errors" OFF)
option(FORMATION_BUILD_BENCH "Build apps/formation-bench (needs Google Benchmark)" ${formation_top_level})
option(FORMATION_INSTALL "Install rules and the CMake package (docs/library.md)" ${formation_top_level})

# A compiler cache, when ccache is installed and no launcher was chosen: the second build folder
# (the sanitizer build) and a fresh clone in another folder reuse what was compiled before with
# the same flags. CCACHE_BASEDIR makes the paths under this tree relative, so clones in
# different folders share cache entries. The objects are the same as without it.
option(FORMATION_CCACHE "Compile through ccache when it is installed" ${formation_top_level})
if(FORMATION_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FORMATION_CCACHE_PROGRAM ccache)
  if(FORMATION_CCACHE_PROGRAM)
    set(formation_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
        ${FORMATION_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${formation_launcher})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${formation_launcher})
  endif()
endif()

if(formation_top_level AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # a parent project chooses its own
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)

# Process start (docs/performance.md, "The process"): link HDF5 (Debian's libhdf5_serial.a
# without its optional ROS3/S3 driver, so no curl, GnuTLS or Kerberos), its filters' archives,
# yaml-cpp and libstdc++ statically where the archives exist, with --as-needed and hidden
# visibility: a run then loads 4 shared objects instead of ~40. NLopt stays shared (Debian ships
# no archive). Off under the sanitizers, whose runtimes want the shared libstdc++.
option(FORMATION_STATIC_DEPS "Link HDF5, yaml-cpp and libstdc++ statically where the archives exist" ON)
set(formation_static OFF)
if(FORMATION_STATIC_DEPS AND NOT FORMATION_SANITIZE AND NOT FORMATION_FUZZ)
  set(formation_static ON)
endif()
set(formation_hdf5_static "")
set(formation_yaml_static "")
if(formation_static)
  get_filename_component(formation_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
  find_library(FORMATION_HDF5_ARCHIVE NAMES libhdf5_serial.a libhdf5.a
               HINTS ${formation_hdf5_dir} ${HDF5_C_LIBRARY_DIRS} NO_CMAKE_SYSTEM_PATH)
  if(NOT FORMATION_HDF5_ARCHIVE)
    find_library(FORMATION_HDF5_ARCHIVE NAMES libhdf5_serial.a libhdf5.a)
  endif()
  find_library(FORMATION_SZ_ARCHIVE NAMES libsz.a)
  find_library(FORMATION_AEC_ARCHIVE NAMES libaec.a)
  find_library(FORMATION_Z_ARCHIVE NAMES libz.a)
  find_library(FORMATION_YAML_ARCHIVE NAMES libyaml-cpp.a)
  if(FORMATION_HDF5_ARCHIVE AND FORMATION_SZ_ARCHIVE AND FORMATION_AEC_ARCHIVE AND FORMATION_Z_ARCHIVE)
    set(formation_hdf5_static ${FORMATION_HDF5_ARCHIVE} ${FORMATION_SZ_ARCHIVE}
        ${FORMATION_AEC_ARCHIVE} ${FORMATION_Z_ARCHIVE} ${CMAKE_DL_LIBS} m)
  endif()
  if(FORMATION_YAML_ARCHIVE)
    set(formation_yaml_static ${FORMATION_YAML_ARCHIVE})
  endif()
  add_link_options(-static-libstdc++ -static-libgcc -Wl,--as-needed -Wl,-O1)
  set(CMAKE_CXX_VISIBILITY_PRESET hidden)
  set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
  message(STATUS "formation: static HDF5: ${formation_hdf5_static}; static yaml-cpp: ${formation_yaml_static}")
endif()
find_package(Threads REQUIRED)

# yaml-cpp as one target: the archive (above) or the package's target.
add_library(formation_yaml_cpp INTERFACE)
if(formation_yaml_static)
  get_target_property(formation_yaml_inc yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  if(formation_yaml_inc)
    target_include_directories(formation_yaml_cpp INTERFACE ${formation_yaml_inc})
  endif()
  target_link_libraries(formation_yaml_cpp INTERFACE ${formation_yaml_static})
else()
  target_link_libraries(formation_yaml_cpp INTERFACE yaml-cpp)
endif()

# HDF5's C library as one target: CMake's imported hdf5::hdf5 (FindHDF5 of CMake 3.19+), else
# FindHDF5's variables.
add_library(formation_hdf5 INTERFACE)
if(formation_hdf5_static)
  target_link_libraries(formation_hdf5 INTERFACE ${formation_hdf5_static} Threads::Threads)
  target_include_directories(formation_hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(formation_hdf5 INTERFACE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
elseif(TARGET hdf5::hdf5)
  # Installed (docs/library.md): the libraries FindHDF5 found, so that a consumer of the package
  # needs no FindHDF5 (which wants the C language enabled).
  target_link_libraries(formation_hdf5 INTERFACE $<BUILD_INTERFACE:hdf5::hdf5>
                        "$<INSTALL_INTERFACE:${HDF5_C_LIBRARIES}>")
else()
  target_link_libraries(formation_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_include_directories(formation_hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(formation_hdf5 INTERFACE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
endif()

# Version string with the git commit when built from a checkout (`formation-sim --version` and
# the result file's provenance, docs/result-format.md), of this project's own checkout (also
# under another project's add_subdirectory).
set(FORMATION_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE FORMATION_GIT_COMMIT
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

# Common warning flags for every target of ours.
add_library(formation_warnings INTERFACE)
target_compile_options(formation_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FORMATION_WERROR)
  target_compile_options(formation_warnings INTERFACE -Werror)
endif()

include(cmake/sanitize.cmake)  # FORMATION_SANITIZE, FORMATION_FUZZ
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
# The benchmarks (Google Benchmark, Debian's libbenchmark-dev; docs/performance.md); skipped when
# it is not installed.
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
