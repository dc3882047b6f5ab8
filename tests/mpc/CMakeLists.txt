# src/mpc: the condensings (SMPC/MMPC and AMPC), NMPC, and the allocation-free control step.
formation_add_test(test_mpc
  SOURCES condensed_qp_test.cpp affine_condensed_qp_test.cpp nmpc_test.cpp nmpc_sqp_test.cpp
          structured_qp_test.cpp
  LIBS formation::mpc formation::model)
# It interposes glibc's malloc family to count allocations, which AddressSanitizer's own
# allocator owns: not built in the sanitizer build (FORMATION_SANITIZE, docs/testing.md).
# It also compiles the controllers' sources itself with EIGEN_RUNTIME_NO_MALLOC and assertions on
# (-UNDEBUG: Eigen's guard is an eigen_assert), so every Eigen function in the binary carries the
# guard (no ODR mix with the library build).
# The sources are the libraries' own lists (formation_library_sources, cmake/formation_library.cmake).
if(NOT FORMATION_SANITIZE)
  formation_library_sources(controller_sources model reference qp mpc)
  formation_add_test(test_no_allocation
    SOURCES no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp
            ${controller_sources}
    LIBS Eigen3::Eigen NLopt::nlopt)
  target_include_directories(test_no_allocation PRIVATE ${FORMATION_INCLUDE_ROOT}
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(test_no_allocation PRIVATE -UNDEBUG)
  target_compile_features(test_no_allocation PRIVATE cxx_std_17)
endif()
