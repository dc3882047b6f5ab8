# src/mpc: the condensings (SMPC/MMPC and AMPC), NMPC, and the allocation-free control step.
formation_add_test(test_mpc
  SOURCES condensed_qp_test.cpp affine_condensed_qp_test.cpp nmpc_test.cpp nmpc_sqp_test.cpp
          structured_qp_test.cpp
  LIBS formation::mpc formation::model)
# The control step never allocates (formation_add_no_allocation_test, tests/CMakeLists.txt): the
# controllers' sources compiled again with Eigen's guard, so every Eigen function in the binary
# carries it (no ODR mix with the library build); the sources are the libraries' own lists
# (formation_library_sources, cmake/formation_library.cmake).
formation_library_sources(controller_sources model reference qp mpc)
formation_add_no_allocation_test(test_no_allocation
  SOURCES no_allocation_test.cpp ${controller_sources}
  LIBS Eigen3::Eigen NLopt::nlopt)
