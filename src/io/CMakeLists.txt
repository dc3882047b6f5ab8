# Two libraries of the io layer.

# formation_scenario_io (formation::scenario_io): scenario YAML loading (docs/scenario-format.md):
# a source-located YAML tree built from yaml-cpp's event stream (yaml_tree), typed values
# (scenario_values), the one schema table (scenario_schema; its entries built by
# scenario_fields.hpp, looked up and printed as Markdown by scenario_keys), reading it into a
# validated Scenario (scenario_reader), include resolution and --set overrides (scenario_loader),
# the resolved-YAML printer (scenario_printer), and reading untrusted files (safe_read).
# Its headers hold the resolved Scenario; yaml-cpp appears in yaml_tree.cpp only.
formation_add_library(scenario_io
  SOURCES yaml_tree.cpp scenario_values.cpp scenario_schema.cpp scenario_keys.cpp
          scenario_reader.cpp scenario_loader.cpp scenario_printer.cpp safe_read.cpp
          scenario_monte_carlo.cpp scenario_variation.cpp scenario_key_path.cpp
  PUBLIC formation::scenario
  PRIVATE yaml-cpp)

# formation_results_io (formation::results_io): the HDF5 result file (docs/result-format.md;
# result_writer and result_reader on HDF5's C API through the private hdf5_handles) and the
# --summary-csv appender (summary_csv), both replacing their file atomically (atomic_file).
# Its headers include scenario/run_result.hpp; HDF5 appears in result_writer.cpp,
# result_reader.cpp and the private io/hdf5_handles.hpp only (not installed).
formation_add_library(results_io
  SOURCES hdf5_handles.cpp result_writer.cpp result_reader.cpp summary_csv.cpp
          atomic_file.cpp monte_carlo_group_check.cpp
  PUBLIC formation::scenario
  PRIVATE hdf5::hdf5
  PRIVATE_HEADERS hdf5_handles.hpp monte_carlo_group_check.hpp)
# The estimator's and the datalink's sections of the schema table (scenario_link_fields).
target_sources(formation_scenario_io PRIVATE scenario_link_fields.cpp)
