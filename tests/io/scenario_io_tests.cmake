# scenario_io tests: loading, defaults, includes, --set, round trip, the bad-input corpus
# (tests/bad_input/*.yaml, one mistake per file, each with its expected message), the schema table
# against the loader, and the settings structs' validate().
formation_add_test(test_scenario_io
    SOURCES
        ${CMAKE_CURRENT_LIST_DIR}/scenario_loader_test.cpp
        ${CMAKE_CURRENT_LIST_DIR}/scenario_bad_input_test.cpp
        ${CMAKE_CURRENT_LIST_DIR}/scenario_schema_test.cpp
        ${CMAKE_CURRENT_LIST_DIR}/settings_validate_test.cpp
    LIBS formation::scenario_io)

# docs/scenario-format.md's generated key table is exactly `formation-sim schema`
# (scripts/update_schema_doc.sh rewrites it).
add_test(NAME schema_doc_up_to_date
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/schema_doc_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR}/docs/scenario-format.md
                 ${PROJECT_SOURCE_DIR}/scripts/update_schema_doc.sh)
set_tests_properties(schema_doc_up_to_date PROPERTIES LABELS "cli" TIMEOUT 60)
