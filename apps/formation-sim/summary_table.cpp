#include "summary_table.hpp"

#include <algorithm>

#include <cstdio>
#include <string>

namespace formation {
namespace {
double metric(const ControllerResult& r, const std::string& name) {
  for (const auto& [key, value] : r.metrics) {
    if (key == name) return value;
  }
  return 0.0;
}
}  // namespace

void print_summary_table(std::ostream& out, const Scenario& s,
                         const std::vector<ControllerResult>& results) {
  char line[512];
  std::snprintf(line, sizeof line, "%s: %g s, dt %g s, %d steps, horizon %d, noise %g m, seed %llu\n",
                s.name.c_str(), s.duration_s, s.dt_s, s.num_steps(), s.mpc.horizon,
                s.sensors.leader_position_noise_m, static_cast<unsigned long long>(s.seed));
  out << line;
  int width = 10;  // the controller column: as wide as its longest name ("mmpc/wing_left")
  for (const ControllerResult& r : results) width = std::max(width, static_cast<int>(r.controller.size()));
  // The step time (solve_time_*_us) as mean, p50, p99 and max: a mean above the p99 then reads
  // as a few slow steps. solve_fail counts the steps whose solver reported a failure
  // (qp_failures: the QP for smpc/mmpc/ampc, NLopt for nmpc; docs/result-format.md).
  std::snprintf(line, sizeof line, "%-*s %9s %10s %9s %9s %9s %10s %6s %12s %11s %11s %11s %10s\n",
                width, "controller", "settle_s", "iae_m_s", "final_m", "over_x_m", "over_y_m", "min_sep_m",
                "models", "step_mean_us", "step_p50_us", "step_p99_us", "step_max_us", "solve_fail");
  out << line;
  const auto print_row = [&](const ControllerResult& r) {
    std::snprintf(line, sizeof line,
                  "%-*s %9.2f %10.2f %9.3f %9.3f %9.3f %10.2f %6.0f %12.2f %11.2f %11.2f %11.2f %10.0f%s\n",
                  width, r.controller.c_str(), metric(r, "settle_time_s"), metric(r, "iae_m_s"),
                  metric(r, "final_error_m"), metric(r, "overshoot_x_m"), metric(r, "overshoot_y_m"),
                  metric(r, "min_separation_m"), metric(r, "num_models"),
                  metric(r, "solve_time_mean_us"), metric(r, "solve_time_p50_us"),
                  metric(r, "solve_time_p99_us"), metric(r, "solve_time_max_us"),
                  metric(r, "qp_failures"), r.completed ? "" : ("  [stopped: " + r.status_text + "]").c_str());
    out << line;
  };
  // With followers, a formation group (no '/') comes before its followers in the file; the table
  // shows the followers first, then the formation's smallest distance between any two aircraft.
  const ControllerResult* formation = nullptr;
  const auto print_formation = [&]() {
    if (formation == nullptr) return;
    std::snprintf(line, sizeof line, "%-*s formation: min separation of any two aircraft %.2f m%s\n",
                  width, formation->controller.c_str(), metric(*formation, "min_separation_m"),
                  formation->completed ? "" : ("  [stopped: " + formation->status_text + "]").c_str());
    out << line;
    formation = nullptr;
  };
  for (const ControllerResult& r : results) {
    if (s.has_follower_list && r.controller.find('/') == std::string::npos) {
      print_formation();
      formation = &r;
      continue;
    }
    print_row(r);
  }
  print_formation();
}

}  // namespace formation
