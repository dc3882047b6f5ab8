# scenario_io tests: loading, defaults, includes, --set, round trip, and the bad-input corpus
# (tests/bad_input/*.yaml, one mistake per file, each with its expected message).
formation_add_test(test_scenario_io
    SOURCES
        ${CMAKE_CURRENT_LIST_DIR}/scenario_loader_test.cpp
        ${CMAKE_CURRENT_LIST_DIR}/scenario_bad_input_test.cpp
    LIBS formation::scenario_io)
