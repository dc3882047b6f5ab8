include(${CMAKE_CURRENT_SOURCE_DIR}/scenario_io_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/results_io_tests.cmake)
