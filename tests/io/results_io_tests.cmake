# results_io tests: HDF5 round trip, independent readers (h5dump, h5py), atomicity, summary CSV.
formation_add_test(test_results_io
    SOURCES
        ${CMAKE_CURRENT_LIST_DIR}/results_file_test.cpp
        ${CMAKE_CURRENT_LIST_DIR}/results_csv_test.cpp
    LIBS formation::results_io)
# The tests also write foreign HDF5 files with the C API.
if(TARGET hdf5::hdf5)
  target_link_libraries(test_results_io PRIVATE hdf5::hdf5)
else()
  target_link_libraries(test_results_io PRIVATE ${HDF5_C_LIBRARIES})
  target_include_directories(test_results_io PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
endif()
target_compile_definitions(test_results_io PRIVATE
    FORMATION_RESULTS_CHECKER="${CMAKE_CURRENT_LIST_DIR}/results_check_h5.py")
