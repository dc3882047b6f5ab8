# formation_analysis (formation::analysis): the logic of `formation-sim compare` and
# `formation-sim diff` (README.md, "Comparing controllers and checking for regressions") on
# result files read by formation::results_io.
# compare.hpp includes scenario/run_result.hpp, diff.hpp io/result_file.hpp.
formation_add_library(analysis
  SOURCES compare.cpp diff.cpp paired_stats.cpp mt19937_64_block.cpp monte_carlo_compare.cpp
  PUBLIC formation::results_io formation::scenario)
