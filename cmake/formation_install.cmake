# `cmake --install build --prefix P` (docs/library.md): the libraries of src/ and their public
# headers (include/formation/<layer>/), the formation-sim CLI, the user scripts, scenarios/ and
# configs/ (share/formation/), and the CMake package: find_package(formation CONFIG) gives
# formation::formation (every library) and formation::<library> (model, reference, qp, mpc,
# scenario, sim, scenario_io, results_io, analysis).
include(CMakePackageConfigHelpers)

# formation::formation: everything.
get_property(formation_libraries GLOBAL PROPERTY FORMATION_LIBRARIES)
add_library(formation_all INTERFACE)
add_library(formation::formation ALIAS formation_all)
set_target_properties(formation_all PROPERTIES EXPORT_NAME formation)
target_link_libraries(formation_all INTERFACE ${formation_libraries})

if(NOT FORMATION_INSTALL)
  return()
endif()

set(formation_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/formation)
set(formation_data_dir ${CMAKE_INSTALL_DATADIR}/formation)

# Public headers: every .hpp of each layer's folder but its private ones (formation_add_library's
# PRIVATE_HEADERS).
get_property(formation_layers GLOBAL PROPERTY FORMATION_LAYERS)
list(REMOVE_DUPLICATES formation_layers)
foreach(layer IN LISTS formation_layers)
  file(GLOB headers RELATIVE ${PROJECT_SOURCE_DIR}/src/${layer} CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/src/${layer}/*.hpp)
  get_property(private_headers GLOBAL PROPERTY FORMATION_PRIVATE_HEADERS_${layer})
  if(private_headers)
    list(REMOVE_ITEM headers ${private_headers})
  endif()
  list(TRANSFORM headers PREPEND ${PROJECT_SOURCE_DIR}/src/${layer}/)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/formation/${layer})
endforeach()

# The libraries are static (CMake's default), so a consumer links their private dependencies
# too: the exported targets name them by their packages' targets (yaml-cpp, hdf5::hdf5,
# NLopt::nlopt), which the package config finds with find_dependency.
install(TARGETS ${formation_libraries} formation_all
        EXPORT formationTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS formation-sim EXPORT formationTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT formationTargets NAMESPACE formation:: DESTINATION ${formation_cmake_dir})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/formationConfig.cmake.in
    ${PROJECT_BINARY_DIR}/formationConfig.cmake
    INSTALL_DESTINATION ${formation_cmake_dir}
    PATH_VARS formation_data_dir)
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/formationConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/formationConfig.cmake
              ${PROJECT_BINARY_DIR}/formationConfigVersion.cmake
        DESTINATION ${formation_cmake_dir})

# Data and the user scripts (the developer ones, setup, test, bench, golden, stay in the tree),
# in the repository's relative layout so that includes (../configs/paper.yaml) and the scripts'
# own paths hold.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/configs
        DESTINATION ${formation_data_dir})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot.py ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot_horizon.py
                 ${PROJECT_SOURCE_DIR}/scripts/sweep.sh ${PROJECT_SOURCE_DIR}/scripts/sweep.slurm
        DESTINATION ${formation_data_dir}/scripts)
# The Python reader the plot scripts import, where there is one (python/ beside scripts/).
if(EXISTS ${PROJECT_SOURCE_DIR}/python)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python DESTINATION ${formation_data_dir}
          PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE
          PATTERN build EXCLUDE PATTERN "*.egg-info" EXCLUDE)  # what `pip install ./python` leaves
endif()
