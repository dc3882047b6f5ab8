# scenario_io tests: loading, defaults, includes, --set, round trip, the bad-input corpus
# (tests/bad_input/*.yaml, one mistake per file, each with its expected message), the schema table
# against the loader.
formation_add_test(test_scenario_io
    SOURCES scenario_loader_test.cpp scenario_bad_input_test.cpp scenario_schema_test.cpp
            scenario_link_keys_test.cpp
    LIBS formation::scenario_io)

# docs/scenario-format.md's generated key table is exactly `formation-sim schema`
# (scripts/update_schema_doc.sh rewrites it).
add_test(NAME schema_doc_up_to_date
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema_doc_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR}/docs/scenario-format.md
                 ${PROJECT_SOURCE_DIR}/scripts/update_schema_doc.sh)
set_tests_properties(schema_doc_up_to_date PROPERTIES LABELS "cli" TIMEOUT 60)

# results_io tests: the result file's round trip, files written before read again, independent
# readers (h5dump, h5py), atomicity, summary CSV. The tests also write foreign HDF5 files with
# the C API (hdf5::hdf5).
formation_add_test(test_results_io
    SOURCES results_file_test.cpp results_csv_test.cpp
    LIBS formation::results_io hdf5::hdf5)
target_compile_definitions(test_results_io PRIVATE
    FORMATION_RESULTS_CHECKER="${CMAKE_CURRENT_SOURCE_DIR}/results_check_h5.py")
