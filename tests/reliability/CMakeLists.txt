# Reliability tests (docs/testing.md): faults, determinism, hostile files and paths, sweep values
# kept literal, Monte Carlo under hostile use, and the run progress bar.
# End-to-end through the executable; results read back with h5py (/usr/bin/python3).
add_test(NAME reliability_faults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME reliability_determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME reliability_hostile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME reliability_sweep_literal
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_literal_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME reliability_monte_carlo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monte_carlo_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME run_progress_bar
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py
                 $<TARGET_FILE:formation-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(reliability_faults reliability_determinism reliability_hostile
                     reliability_sweep_literal reliability_monte_carlo run_progress_bar
                     PROPERTIES LABELS "reliability" TIMEOUT 600)
