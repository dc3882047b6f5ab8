# The formation-sim command line.
add_executable(formation-sim
    # run, check and schema: the entry point, the run command (its output path checks, the stdout
    # check, terminal-safe text), the summary table, the version strings, the key table
    main.cpp
    run_command.cpp
    output_path.cpp
    stdout_check.cpp
    terminal_text.cpp
    monte_carlo_run.cpp
    monte_carlo_plan.cpp
    monte_carlo_compare.cpp
    schema_command.cpp
    help_command.cpp
    signals.cpp
    progress.cpp
    summary_table.cpp
    version.cpp
    command_line.cpp
    # compare and diff; their logic lives in src/analysis
    analysis_commands.cpp
    compare_command.cpp
    diff_command.cpp)
target_include_directories(formation-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(formation-sim PRIVATE
    FORMATION_VERSION="${PROJECT_VERSION}"
    FORMATION_GIT_COMMIT="${FORMATION_GIT_COMMIT}"
    FORMATION_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
# NLopt, HDF5 and Eigen are here for version.cpp, which takes the libraries' versions
# (nlopt_version, HDF5's and Eigen's macros) for --version and the result file's
# `dependencies` attribute.
target_link_libraries(formation-sim PRIVATE
    formation::sim formation::scenario_io formation::results_io formation::analysis
    CLI11::CLI11 nlohmann_json::nlohmann_json NLopt::nlopt hdf5::hdf5 Eigen3::Eigen Threads::Threads
    formation_warnings)
