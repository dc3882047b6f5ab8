#include "formation/scenario/monte_carlo_settings.hpp"

#include <cmath>

namespace formation {

int VaryEntry::dimension() const {
  if (kind == Kind::kChoice) return 0;
  return static_cast<int>(lo.size());
}

std::optional<SettingsError> MonteCarloSettings::validate() const {
  if (auto e = check_number("runs", runs, kRunsRange)) return e;
  for (const VaryEntry& v : vary) {
    const std::string field = "vary." + v.key;
    if (v.kind == VaryEntry::Kind::kChoice) {
      if (v.choices.empty()) return SettingsError{field, "at least one choice", "none", ""};
      continue;
    }
    for (std::size_t i = 0; i < v.lo.size(); ++i) {
      if (!std::isfinite(v.lo[i]) || !std::isfinite(v.hi[i])) {
        return SettingsError{field, "finite parameters", "a non-finite one", ""};
      }
      if (v.kind == VaryEntry::Kind::kUniform && !(v.lo[i] <= v.hi[i])) {
        return SettingsError{field, "lo <= hi", "lo > hi", ""};
      }
      if (v.kind == VaryEntry::Kind::kNormal && !(v.hi[i] >= 0)) {
        return SettingsError{field, "a standard deviation >= 0", "a negative one", ""};
      }
    }
  }
  return std::nullopt;
}

}  // namespace formation
