target_sources(formation-sim PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/run_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/schema_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/signals.cpp
    ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
    ${CMAKE_CURRENT_LIST_DIR}/summary_table.cpp
    ${CMAKE_CURRENT_LIST_DIR}/version.cpp)
