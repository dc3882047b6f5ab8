# The installed package (docs/library.md): install this build to a temporary prefix, check the
# public headers (Eigen only), move the prefix, build examples/ against the moved prefix and run
# both, and configure the project under another's add_subdirectory (the git commit of its own
# checkout). The sanitizer build runs it with the sanitizer flags on the examples too.
if(FORMATION_INSTALL AND NOT FORMATION_FUZZ)
  get_target_property(formation_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(formation_example_flags "")
  if(FORMATION_SANITIZE)
    set(formation_example_flags "-fsanitize=address,undefined -fno-sanitize-recover=undefined")
  endif()
  add_test(NAME install_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} "${formation_eigen_include}" "${formation_example_flags}")
  set_tests_properties(install_package PROPERTIES LABELS "install" TIMEOUT 240)
endif()
