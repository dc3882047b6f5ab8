#include "scenario/scenario.hpp"

#include <cmath>

namespace formation {

int Scenario::num_steps() const { return static_cast<int>(std::llround(duration_s / dt_s)); }

}  // namespace formation
