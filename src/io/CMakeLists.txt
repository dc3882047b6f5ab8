# Two libraries, each described in its own fragment (one owner each):
#   formation_scenario_io  (formation::scenario_io)  scenario YAML loading, --set, to_yaml
#   formation_results_io   (formation::results_io)   HDF5 result file, summary CSV
include(${CMAKE_CURRENT_SOURCE_DIR}/scenario_io.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/results_io.cmake)
