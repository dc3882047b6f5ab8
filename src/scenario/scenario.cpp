#include "scenario/scenario.hpp"

#include <cmath>

namespace formation {

int Scenario::num_steps() const { return static_cast<int>(std::llround(duration_s / dt_s)); }

const std::vector<std::string>& known_controller_names() {
  static const std::vector<std::string> names = {"smpc", "mmpc", "ampc", "nmpc"};
  return names;
}

}  // namespace formation
