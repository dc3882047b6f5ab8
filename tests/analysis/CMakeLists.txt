# Tests of the analysis (compare, diff) and the golden regression (docs/testing.md).
formation_add_test(test_analysis
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis_test.cpp
    LIBS formation::analysis)

add_test(NAME analysis_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis_cli_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(analysis_cli PROPERTIES LABELS "cli" TIMEOUT 300)

# Golden regression (label golden): scripts/bless_golden.sh regenerates the paper scenarios'
# results with the freshly built CLI (the same recipe that made tests/golden/), then each is
# diffed against its golden file bit for bit (rtol 0, atol 0; solve times are never compared) and
# the compare verdicts checked against verdicts.txt.
set(golden_dir ${PROJECT_SOURCE_DIR}/tests/golden)
set(fresh_dir ${CMAKE_CURRENT_BINARY_DIR}/golden_fresh)
add_test(NAME golden_generate
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/bless_golden.sh
                 --exe $<TARGET_FILE:formation-sim> --out ${fresh_dir})
set_tests_properties(golden_generate PROPERTIES LABELS "golden" TIMEOUT 300
                     FIXTURES_SETUP golden_fresh)
file(GLOB golden_files CONFIGURE_DEPENDS ${golden_dir}/*.h5)
foreach(golden_file ${golden_files})
  get_filename_component(case ${golden_file} NAME_WE)
  add_test(NAME golden_diff_${case}
           COMMAND $<TARGET_FILE:formation-sim> diff --rtol 0 --atol 0 ${golden_file}
                   ${fresh_dir}/${case}.h5)
  set_tests_properties(golden_diff_${case} PROPERTIES LABELS "golden" TIMEOUT 120
                       FIXTURES_REQUIRED golden_fresh)
endforeach()
# A file of the previous layout (float counts, no descriptions) read by compare and diff, and
# every value of it found in the fresh run of the same case.
add_test(NAME golden_old_layout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/old_layout_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR} ${fresh_dir})
set_tests_properties(golden_old_layout PROPERTIES LABELS "golden" TIMEOUT 120
                     FIXTURES_REQUIRED golden_fresh)
add_test(NAME golden_verdicts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_verdicts.sh $<TARGET_FILE:formation-sim>
                 ${fresh_dir} ${golden_dir})
set_tests_properties(golden_verdicts PROPERTIES LABELS "golden" TIMEOUT 120
                     FIXTURES_REQUIRED golden_fresh)

# Monte Carlo: paired statistics against scipy fixtures, and the CLI end to end (docs/monte-carlo.md).
formation_add_test(test_paired_stats
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/paired_stats_test.cpp ${CMAKE_CURRENT_LIST_DIR}/variation_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/mt19937_64_block_test.cpp
    LIBS formation::analysis)
add_test(NAME monte_carlo_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monte_carlo_cli_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(monte_carlo_cli PROPERTIES LABELS "cli" TIMEOUT 300)
