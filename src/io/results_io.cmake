# results_io: the HDF5 result file (SPEC section 7) and the --summary-csv appender (section 6).
add_library(formation_results_io
    ${CMAKE_CURRENT_LIST_DIR}/result_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/summary_csv.cpp
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp)
add_library(formation::results_io ALIAS formation_results_io)
target_include_directories(formation_results_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
if(TARGET hdf5::hdf5)
  # Imported target of CMake's FindHDF5 (3.19+): carries include dirs and definitions.
  set(_formation_hdf5_lib hdf5::hdf5)
else()
  set(_formation_hdf5_lib ${HDF5_C_LIBRARIES})
  target_include_directories(formation_results_io PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(formation_results_io PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
endif()
target_link_libraries(formation_results_io
    PUBLIC Eigen3::Eigen
    PRIVATE ${_formation_hdf5_lib} formation_warnings)
unset(_formation_hdf5_lib)
target_compile_features(formation_results_io PUBLIC cxx_std_17)
