# Two libraries of the io layer.

# formation_scenario_io (formation::scenario_io): scenario YAML loading (docs/scenario-format.md):
# a source-located YAML tree built from yaml-cpp's event stream (yaml_tree), typed values
# (scenario_values), the one schema table (scenario_schema; its entries built by
# scenario_fields.hpp, looked up and printed as Markdown by scenario_keys), reading it into a
# validated Scenario (scenario_reader), include resolution and --set overrides (scenario_loader),
# the resolved-YAML printer (scenario_printer), and reading untrusted files (safe_read).
add_library(formation_scenario_io
    yaml_tree.cpp
    scenario_values.cpp
    scenario_schema.cpp
    scenario_keys.cpp
    scenario_reader.cpp
    scenario_loader.cpp
    scenario_printer.cpp
    safe_read.cpp
    scenario_monte_carlo.cpp
    scenario_variation.cpp)
add_library(formation::scenario_io ALIAS formation_scenario_io)
target_include_directories(formation_scenario_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Its headers hold the resolved Scenario; yaml-cpp appears in yaml_tree.cpp only.
target_link_libraries(formation_scenario_io
    PUBLIC formation::scenario
    PRIVATE formation_yaml_cpp formation_warnings)
target_compile_features(formation_scenario_io PUBLIC cxx_std_17)

# formation_results_io (formation::results_io): the HDF5 result file (docs/result-format.md;
# result_writer, result_reader, on the private hdf5_handles) and the --summary-csv appender
# (summary_csv), both replacing their file atomically (atomic_file).
add_library(formation_results_io
    hdf5_handles.cpp
    result_writer.cpp
    result_reader.cpp
    summary_csv.cpp
    atomic_file.cpp)
add_library(formation::results_io ALIAS formation_results_io)
target_include_directories(formation_results_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Its headers include scenario/run_result.hpp; HDF5 appears in the .cpp files and the private
# io/hdf5_handles.hpp only.
target_link_libraries(formation_results_io
    PUBLIC formation::scenario
    PRIVATE formation_hdf5 formation_warnings)
target_compile_features(formation_results_io PUBLIC cxx_std_17)
