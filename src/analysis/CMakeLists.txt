# formation_analysis (formation::analysis): the logic of `formation-sim compare` and
# `formation-sim diff` (README.md, "Comparing controllers and checking for regressions") on
# result files read by formation::results_io.
add_library(formation_analysis compare.cpp diff.cpp paired_stats.cpp monte_carlo_compare.cpp)
add_library(formation::analysis ALIAS formation_analysis)
target_include_directories(formation_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
# compare.hpp includes scenario/run_result.hpp, diff.hpp io/result_file.hpp.
target_link_libraries(formation_analysis PUBLIC formation::results_io formation::scenario
                      PRIVATE formation_warnings)
target_compile_features(formation_analysis PUBLIC cxx_std_17)
