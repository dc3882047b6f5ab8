# analysis: the logic of `formation-sim compare` and `formation-sim diff` (SPEC section 6) on
# result files read by formation::results_io. Layering: io < analysis < apps.
add_library(formation_analysis compare.cpp diff.cpp)
add_library(formation::analysis ALIAS formation_analysis)
target_include_directories(formation_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formation_analysis PUBLIC formation::results_io PRIVATE formation_warnings)
target_compile_features(formation_analysis PUBLIC cxx_std_17)
