# formation_add_library(NAME SOURCES a.cpp ... [PUBLIC dep ...] [PRIVATE dep ...]
#                       [PRIVATE_HEADERS x.hpp ...])
# One library of src/: target formation_NAME with the alias formation::NAME (the same name in the
# installed package, docs/library.md), C++17, our warning flags (private), and its dependencies:
# PUBLIC for what its public headers include, PRIVATE for what only its .cpp files do.
#
# Headers are included as "formation/<layer>/file.hpp", in the tree and installed alike: in the
# tree through the include root ${FORMATION_INCLUDE_ROOT} (build/include, whose formation/ is a
# link to src/), installed from <prefix>/include. Every .hpp of the layer's folder is installed to
# include/formation/<layer>/ except PRIVATE_HEADERS (those including a dependency other than
# Eigen, e.g. HDF5, which consumers need not have); cmake/formation_install.cmake installs them.
set(FORMATION_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${FORMATION_INCLUDE_ROOT})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src ${FORMATION_INCLUDE_ROOT}/formation SYMBOLIC)

include(GNUInstallDirs)

function(formation_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE;PRIVATE_HEADERS" ${ARGN})
  set(target formation_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(formation::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${FORMATION_INCLUDE_ROOT}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC}
                        PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:formation_warnings>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_property(GLOBAL APPEND PROPERTY FORMATION_LIBRARIES ${target})

  get_filename_component(layer ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set_property(GLOBAL APPEND PROPERTY FORMATION_LAYERS ${layer})
  set_property(GLOBAL APPEND PROPERTY FORMATION_PRIVATE_HEADERS_${layer} ${ARG_PRIVATE_HEADERS})
  # The sources, absolute, for the tests that compile a library again with other flags
  # (formation_library_sources below).
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE sources)
  set_property(GLOBAL PROPERTY FORMATION_SOURCES_${name} ${sources})
endfunction()

# formation_library_sources(OUT name ...): the sources (absolute paths) of the libraries
# formation::name ..., in that order, as their formation_add_library lists them: a test that
# compiles them itself (tests/mpc, the allocation guard) gets a new source file with no edit.
function(formation_library_sources out)
  set(all)
  foreach(name IN LISTS ARGN)
    get_property(sources GLOBAL PROPERTY FORMATION_SOURCES_${name})
    if(NOT sources)
      message(FATAL_ERROR "formation_library_sources: no library formation::${name}")
    endif()
    list(APPEND all ${sources})
  endforeach()
  set(${out} ${all} PARENT_SCOPE)
endfunction()
