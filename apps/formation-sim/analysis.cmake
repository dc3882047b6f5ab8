# compare and diff (SPEC section 6); their logic lives in src/analysis (formation::analysis).
target_sources(formation-sim PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/analysis_commands.cpp
    ${CMAKE_CURRENT_LIST_DIR}/compare_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diff_command.cpp)
target_link_libraries(formation-sim PRIVATE formation::analysis)
