#pragma once
// Drawing the `vary:` values of a Monte Carlo run (docs/monte-carlo.md). Run i draws from its
// own std::mt19937_64, seeded with variation_seed(S + i): a stream apart from the sensor noise
// (seeded with S + i itself). Entries are drawn in the order of `vary:`, u = ldexp(g(), -64) as
// for the sensor (portable across standard libraries): uniform lo + (hi - lo) u per component,
// normal by Box-Muller (mean + sd sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1]), choice item
// floor(n u).

#include <cstdint>
#include <string>
#include <vector>

#include "formation/scenario/monte_carlo_settings.hpp"

namespace formation {

struct VaryDraw {
  std::vector<double> values;  // the drawn number(s); choice: the item's index
  std::string yaml;            // the value as YAML text (numbers round-trip exact)
};

/// The seed of run seed `run_seed`'s variation stream: splitmix64 of it, so neighbouring runs
/// and the noise stream do not share a state.
std::uint64_t variation_seed(std::uint64_t run_seed);

/// One draw per entry of `vary`, in order.
std::vector<VaryDraw> draw_variation(const std::vector<VaryEntry>& vary, std::uint64_t run_seed);

}  // namespace formation
