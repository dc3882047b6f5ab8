target_sources(formation-sim PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/analysis_commands.cpp)
