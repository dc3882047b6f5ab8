#include "analysis_commands.hpp"

namespace formation {

std::function<int()> add_analysis_commands(CLI::App& /*app*/) {
  return [] { return -1; };
}

}  // namespace formation
