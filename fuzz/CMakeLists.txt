# libFuzzer target on the scenario loader (docs/testing.md). Configure with -DFORMATION_FUZZ=ON
# and clang; scripts/test builds only this target and runs it for a bounded time on the seed
# corpus (scenarios/, configs/, tests/bad_input/).
add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE formation::scenario_io formation_warnings)
target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer)
