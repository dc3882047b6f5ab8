#include "summary_table.hpp"

#include <algorithm>

#include <cstdio>
#include <string>

#include "formation/sim/metric_table.hpp"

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
  // The columns are the metric table's run-table columns (sim/metric_table.hpp), in its order:
  // the step time (solve_time_*_us) as mean, p50, p99 and max, so a mean above the p99 reads as
  // a few slow steps; solve_fail counts the steps whose solver reported a failure (qp_failures,
  // docs/result-format.md).
  std::string header(line, static_cast<std::size_t>(std::snprintf(line, sizeof line, "%-*s", width, "controller")));
  for (const MetricSpec& m : metric_table()) {
    if (m.run_table.header == nullptr) continue;
    std::snprintf(line, sizeof line, " %*s", m.run_table.width, m.run_table.header);
    header += line;
  }
  out << header << '\n';
  const auto print_row = [&](const ControllerResult& r) {
    std::snprintf(line, sizeof line, "%-*s", width, r.controller.c_str());
    std::string row = line;
    for (const MetricSpec& m : metric_table()) {
      if (m.run_table.header == nullptr) continue;
      std::snprintf(line, sizeof line, " %*.*f", m.run_table.width, m.run_table.precision,
                    metric(r, m.name));
      row += line;
    }
    out << row << (r.completed ? "" : "  [stopped: " + r.status_text + "]") << '\n';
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
