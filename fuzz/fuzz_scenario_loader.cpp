// libFuzzer target: any byte string as a scenario file. The loader must either return a scenario
// or throw InputError (a located message); any other exception escaping, a crash, a hang, a leak
// or a sanitizer report is a finding. Includes resolve relative to an empty folder, so fuzzed
// include lists mostly name missing files (an InputError).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "formation/io/errors.hpp"
#include "formation/io/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  formation::LoadedScenario loaded;
  try {
    loaded = formation::load_scenario_from_string(text, "fuzz.yaml", "/nonexistent-fuzz-dir", {});
  } catch (const formation::InputError&) {
    return 0;  // the expected outcome for bad input
  }
  // What was accepted must print and load again (the to_yaml round trip of the loader).
  try {
    formation::load_scenario_from_string(loaded.resolved_yaml, "resolved.yaml",
                                         "/nonexistent-fuzz-dir", {});
  } catch (const formation::InputError& e) {
    std::fprintf(stderr, "accepted scenario whose resolved YAML does not load: %s\n", e.what());
    std::abort();
  }
  return 0;
}
