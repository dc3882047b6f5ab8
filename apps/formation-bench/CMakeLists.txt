# formation-bench: Google Benchmark binary for the QP and the control step of every controller
# (docs/performance.md). Not part of the tests: speed targets live here, not in assertions.
# Run through scripts/bench.sh (repetitions, JSON in results/bench/, the ratio table).
add_executable(formation-bench formation-bench.cpp)
target_link_libraries(formation-bench PRIVATE formation::sim formation::scenario_io
                      formation::results_io formation::mpc formation::qp benchmark::benchmark
                      formation_warnings)
target_include_directories(formation-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(formation-bench PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(formation-bench PRIVATE cxx_std_17)

# formation-qp-count: solves the N = 5 noise-free paper-scenario QPs cold or warm with callgrind's
# instrumentation switched on around the solves only, for instruction counts per solve:
#   valgrind --tool=callgrind --instr-atstart=no formation-qp-count cold
add_executable(formation-qp-count qp_count.cpp)
target_link_libraries(formation-qp-count PRIVATE formation::sim formation::scenario_io
                      formation::mpc formation::qp formation_warnings)
target_include_directories(formation-qp-count PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(formation-qp-count PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(formation-qp-count PRIVATE cxx_std_17)

# formation-phases: the phases of one `formation-sim run` (parse, simulate, metrics, export,
# write) timed in one process, for scripts/process_breakdown.sh.
add_executable(formation-phases process_phases.cpp)
target_link_libraries(formation-phases PRIVATE formation::sim formation::scenario_io
                      formation::results_io formation_warnings)
target_compile_features(formation-phases PRIVATE cxx_std_17)
