include(GoogleTest)

# formation_add_test(NAME SOURCES a.cpp b.cpp LIBS formation::x [LABELS long])
# One GoogleTest binary; its tests are registered with ctest individually.
function(formation_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                                        formation_warnings)
  target_compile_definitions(${name} PRIVATE
      FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FORMATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# A "never allocates" test: SOURCES (the code under test compiled again, in this binary) with
# tests/support/counting_malloc.cpp, which interposes glibc's malloc family to count allocations,
# and Eigen's guard armed (EIGEN_RUNTIME_NO_MALLOC, assertions on: -UNDEBUG, as the guard is an
# eigen_assert). Not in the sanitizer build, whose allocator owns malloc (docs/testing.md).
function(formation_add_no_allocation_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(FORMATION_SANITIZE)
    return()
  endif()
  formation_add_test(${name}
    SOURCES ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
    LIBS ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${FORMATION_INCLUDE_ROOT}
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(${name} PRIVATE -UNDEBUG)
  target_compile_features(${name} PRIVATE cxx_std_17)
endfunction()

# One folder per layer of src/, in layer order, then the end-to-end suites.
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(qp)
add_subdirectory(mpc)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(analysis)
add_subdirectory(scripts)
add_subdirectory(python)
add_subdirectory(reliability)
add_subdirectory(install)
