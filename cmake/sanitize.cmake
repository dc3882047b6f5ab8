# Reliability builds (docs/testing.md), each in its own build folder:
#   -DFORMATION_SANITIZE=ON   everything with AddressSanitizer + UndefinedBehaviorSanitizer
#                             (gcc or clang); scripts/test runs the whole ctest in build-asan/.
#   -DFORMATION_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
#                             adds fuzz/fuzz_scenario_loader (libFuzzer + ASan + UBSan). Only the
#                             loader and the fuzz target need to build there:
#                             cmake --build DIR --target fuzz_scenario_loader
option(FORMATION_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(FORMATION_FUZZ "Build the libFuzzer target of the scenario loader (clang only)" OFF)

if(FORMATION_SANITIZE OR FORMATION_FUZZ)
  # Any undefined behaviour aborts (a test that hits it fails), frames stay readable.
  set(formation_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                           -fno-omit-frame-pointer)
  if(FORMATION_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "FORMATION_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Coverage instrumentation everywhere; the fuzzer's main() is linked into the target only.
    list(APPEND formation_sanitizers -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${formation_sanitizers})
  add_link_options(-fsanitize=address,undefined)
endif()
