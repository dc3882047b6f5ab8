# Tests of formation::qp (each file states the truth it checks against).
formation_add_test(test_qp
  SOURCES random_qp_test.cpp closed_form_test.cpp kkt_test.cpp nlopt_glue_test.cpp
          paths_test.cpp
  LIBS formation::qp)

# Allocation test: its own binary, compiling formation::qp's sources itself (the library's own
# list, formation_library_sources) with EIGEN_RUNTIME_NO_MALLOC and assertions enabled (-UNDEBUG:
# Eigen's guard is an eigen_assert), so every Eigen function in the binary carries the same check
# (no ODR mix with the library build), and a counting replacement of operator new that must not
# leak into other test binaries.
formation_library_sources(qp_sources qp)
formation_add_test(test_qp_no_malloc
  SOURCES no_malloc_test.cpp ${qp_sources}
  LIBS Eigen3::Eigen NLopt::nlopt)
target_include_directories(test_qp_no_malloc PRIVATE ${FORMATION_INCLUDE_ROOT})
target_compile_definitions(test_qp_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_qp_no_malloc PRIVATE -UNDEBUG)
target_compile_features(test_qp_no_malloc PRIVATE cxx_std_17)

# Warm start against the cold solve (recorded closed-loop QPs, random guesses, whole closed loops)
# and the structured condensing against the dense product. The instance recorder is shared with
# the benchmark (apps/formation-bench/qp_instances.hpp).
formation_add_test(test_qp_warm_start
  SOURCES warm_start_test.cpp condensing_structure_test.cpp structured_recorded_test.cpp
  LIBS formation::sim formation::scenario_io)
target_include_directories(test_qp_warm_start PRIVATE ${PROJECT_SOURCE_DIR}/apps/formation-bench)
