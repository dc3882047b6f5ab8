# libFuzzer targets on the scenario loader and the result reader (docs/testing.md). Configure
# with -DFORMATION_FUZZ=ON and clang; scripts/test builds only these targets and runs each for
# a bounded time (the loader on the seed corpus scenarios/, configs/, tests/bad_input/).
add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE formation::scenario_io formation_warnings)
target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)

# libFuzzer target on the result reader (compare, diff): hostile but well-formed HDF5 built from
# the fuzz bytes through the HDF5 API (fuzz_result_reader.cpp).
add_executable(fuzz_result_reader fuzz_result_reader.cpp)
target_link_libraries(fuzz_result_reader PRIVATE formation::results_io hdf5::hdf5 formation_warnings)
target_link_options(fuzz_result_reader PRIVATE -fsanitize=fuzzer)
