# scenario_io: scenario YAML loading (docs/scenario-format.md): a source-located YAML tree built
# from yaml-cpp's event stream (yaml_tree), typed values (scenario_values), the one schema table
# (scenario_schema; its entries built by scenario_fields.hpp, looked up and printed as Markdown by
# scenario_keys), reading it into a validated Scenario (scenario_reader), include resolution and
# --set overrides (scenario_loader), and the resolved-YAML printer (scenario_printer).
add_library(formation_scenario_io
    ${CMAKE_CURRENT_LIST_DIR}/yaml_tree.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_values.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_schema.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_keys.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_reader.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_loader.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scenario_printer.cpp)
add_library(formation::scenario_io ALIAS formation_scenario_io)
target_include_directories(formation_scenario_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formation_scenario_io
    PUBLIC formation::scenario
    PRIVATE yaml-cpp formation_warnings)
target_compile_features(formation_scenario_io PUBLIC cxx_std_17)
