# formation_add_library(NAME SOURCES a.cpp ... [PUBLIC dep ...] [PRIVATE dep ...])
# One library of src/: target formation_NAME with the alias formation::NAME, C++17, the include
# root src/ (headers are included as "layer/file.hpp"), our warning flags (private), and its
# dependencies: PUBLIC for what its public headers include, PRIVATE for what only its .cpp
# files do.
function(formation_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target formation_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(formation::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} formation_warnings)
  target_compile_features(${target} PUBLIC cxx_std_17)
endfunction()
