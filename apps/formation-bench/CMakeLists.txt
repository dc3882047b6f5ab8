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
if(FORMATION_INSTALL)
  install(TARGETS formation-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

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

# formation-daqp-bench: our solver against DAQP on the same instances (docs/performance.md). Only
# with -DFORMATION_DAQP_DIR=<a DAQP source folder with build/libdaqpstat.a>; off by default and
# never needed to build or test.
set(FORMATION_DAQP_DIR "" CACHE PATH "DAQP source folder, built in <dir>/build (optional benchmark)")
if(FORMATION_DAQP_DIR)
  find_library(FORMATION_DAQP_LIB NAMES daqpstat PATHS ${FORMATION_DAQP_DIR}/build NO_DEFAULT_PATH)
  if(NOT FORMATION_DAQP_LIB)
    message(FATAL_ERROR "FORMATION_DAQP_DIR: no libdaqpstat.a in ${FORMATION_DAQP_DIR}/build")
  endif()
  add_executable(formation-daqp-bench daqp_side_by_side.cpp)
  target_include_directories(formation-daqp-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${FORMATION_DAQP_DIR}/include)
  target_link_libraries(formation-daqp-bench PRIVATE formation::sim formation::scenario_io
                        formation::mpc formation::qp ${FORMATION_DAQP_LIB} m formation_warnings)
  target_compile_definitions(formation-daqp-bench PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_features(formation-daqp-bench PRIVATE cxx_std_17)
endif()

# formation-step-tails: p50 / p99 / max of the control step and what the slow steps are.
add_executable(formation-step-tails step_tails.cpp)
target_link_libraries(formation-step-tails PRIVATE formation::sim formation::scenario_io
                      formation_warnings)
target_compile_features(formation-step-tails PRIVATE cxx_std_17)

# formation-structured-warm: the stage-structured QP cold and warm on the same instances.
add_executable(formation-structured-warm structured_warm.cpp)
target_link_libraries(formation-structured-warm PRIVATE formation::sim formation::scenario_io
                      formation::mpc formation_warnings)
target_include_directories(formation-structured-warm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(formation-structured-warm PRIVATE
                           FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_features(formation-structured-warm PRIVATE cxx_std_17)

# formation-hpipm-bench: the stage-structured QP beside HPIPM on the same instances
# (docs/performance.md). Only with -DFORMATION_HPIPM_DIR=<HPIPM install prefix> and
# -DFORMATION_BLASFEO_DIR=<BLASFEO install prefix> (scripts/hpipm_bench.sh builds both outside
# the repository); off by default and never needed to build or test.
set(FORMATION_HPIPM_DIR "" CACHE PATH "HPIPM install prefix (optional benchmark)")
set(FORMATION_BLASFEO_DIR "" CACHE PATH "BLASFEO install prefix (optional benchmark)")
if(FORMATION_HPIPM_DIR)
  find_library(FORMATION_HPIPM_LIB NAMES hpipm PATHS ${FORMATION_HPIPM_DIR}/lib NO_DEFAULT_PATH)
  find_library(FORMATION_BLASFEO_LIB NAMES blasfeo PATHS ${FORMATION_BLASFEO_DIR}/lib
               NO_DEFAULT_PATH)
  if(NOT FORMATION_HPIPM_LIB OR NOT FORMATION_BLASFEO_LIB)
    message(FATAL_ERROR "FORMATION_HPIPM_DIR / FORMATION_BLASFEO_DIR: no libhpipm / libblasfeo in"
                        " ${FORMATION_HPIPM_DIR}/lib, ${FORMATION_BLASFEO_DIR}/lib")
  endif()
  add_executable(formation-hpipm-bench hpipm_side_by_side.cpp)
  target_include_directories(formation-hpipm-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${FORMATION_HPIPM_DIR}/include ${FORMATION_BLASFEO_DIR}/include)
  target_link_libraries(formation-hpipm-bench PRIVATE formation::sim formation::scenario_io
                        formation::mpc ${FORMATION_HPIPM_LIB} ${FORMATION_BLASFEO_LIB} m
                        formation_warnings)
  target_compile_definitions(formation-hpipm-bench PRIVATE
                             FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_features(formation-hpipm-bench PRIVATE cxx_std_17)
endif()
