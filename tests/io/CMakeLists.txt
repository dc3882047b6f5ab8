# scenario_io tests: loading, defaults, includes, --set, round trip, and the bad-input corpus
# (tests/bad_input/*.yaml, one mistake per file, each with its expected message).
formation_add_test(test_scenario_io
    SOURCES scenario_loader_test.cpp scenario_bad_input_test.cpp
    LIBS formation::scenario_io)

# results_io tests: HDF5 round trip, independent readers (h5dump, h5py), atomicity, summary CSV.
# The tests also write foreign HDF5 files with the C API (formation_hdf5).
formation_add_test(test_results_io
    SOURCES results_file_test.cpp results_csv_test.cpp
    LIBS formation::results_io formation_hdf5)
target_compile_definitions(test_results_io PRIVATE
    FORMATION_RESULTS_CHECKER="${CMAKE_CURRENT_SOURCE_DIR}/results_check_h5.py")
