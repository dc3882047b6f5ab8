# End-to-end tests of the formation-sim executable (bash + /usr/bin/python3 with h5py).
add_test(NAME cli_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_end_to_end PROPERTIES LABELS "cli" TIMEOUT 300)
add_test(NAME bad_input_cli
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bad_input/run_cli_cases.sh
                 $<TARGET_FILE:formation-sim> ${PROJECT_SOURCE_DIR}/tests/bad_input)
set_tests_properties(bad_input_cli PROPERTIES LABELS "cli" TIMEOUT 300)
