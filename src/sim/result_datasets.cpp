#include "formation/sim/result_datasets.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "formation/sim/metric_table.hpp"

namespace formation {
namespace {

constexpr ResultGroup kC = ResultGroup::kController;
constexpr ResultGroup kF = ResultGroup::kFormation;
constexpr ResultGroup kMc = ResultGroup::kMonteCarlo;
constexpr NumberType kF64 = NumberType::kFloat64;
constexpr NumberType kI64 = NumberType::kInt64;
constexpr NumberType kU64 = NumberType::kUInt64;

/// Whether `path` matches `pattern`, where '*' stands for a non-empty name without '/'.
bool matches(const std::string& pattern, const std::string& path) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern == path;
  const std::size_t tail = pattern.size() - star - 1;
  if (path.size() < star + tail + 1) return false;
  if (path.compare(0, star, pattern, 0, star) != 0) return false;
  if (path.compare(path.size() - tail, tail, pattern, star + 1, tail) != 0) return false;
  const std::string middle = path.substr(star, path.size() - star - tail);
  return !middle.empty() && middle.find('/') == std::string::npos;
}

/// `rows` with one /monte_carlo row "*/<metric>" per Monte Carlo row of the metric table
/// (its units, type and description) inserted before "varied/*".
std::vector<DatasetSpec> with_monte_carlo_metrics(std::vector<DatasetSpec> rows) {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> out;
    for (const MetricSpec* m : monte_carlo_metric_specs()) out.push_back(std::string("*/") + m->name);
    return out;
  }();
  std::vector<DatasetSpec> metrics;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const MetricSpec& m = *monte_carlo_metric_specs()[i];
    metrics.push_back({kMc, paths[i].c_str(), m.units, m.type, m.description});
  }
  const auto varied = std::find_if(rows.begin(), rows.end(), [](const DatasetSpec& d) {
    return d.group == kMc && std::string(d.path) == "varied/*";
  });
  rows.insert(varied, metrics.begin(), metrics.end());
  return rows;
}

}  // namespace

const std::vector<DatasetSpec>& dataset_table() {
  // Equation numbers: Ru et al. 2014, as in docs/model.md.
  static const std::vector<DatasetSpec> table = with_monte_carlo_metrics({
      {kC, "time", "s", kF64, "Sample time t_k = k dt of the state samples."},
      {kC, "leader/x", "m", kF64, "True leader position, world x."},
      {kC, "leader/y", "m", kF64, "True leader position, world y."},
      {kC, "leader/heading", "rad", kF64, "True leader heading, unwrapped."},
      {kC, "leader/speed", "m/s", kF64, "True leader airspeed."},
      {kC, "follower/x", "m", kF64, "True follower position, world x."},
      {kC, "follower/y", "m", kF64, "True follower position, world y."},
      {kC, "follower/heading", "rad", kF64, "True follower heading (the nose's), unwrapped."},
      {kC, "follower/speed", "m/s", kF64,
       "Follower airframe's actual airspeed (plant with lags only)."},
      {kC, "follower/turn_rate", "rad/s", kF64,
       "Follower airframe's actual yaw rate (plant with lags only)."},
      {kC, "relative/x", "m", kF64, "True relative position x in the leader's frame (5)-(11)."},
      {kC, "relative/y", "m", kF64, "True relative position y in the leader's frame (5)-(11)."},
      {kC, "relative/heading_error", "rad", kF64,
       "True heading error psi, wrapped to (-pi, pi]."},
      {kC, "relative_measured/x", "m", kF64,
       "Relative position x the controller saw (noisy leader position)."},
      {kC, "relative_measured/y", "m", kF64,
       "Relative position y the controller saw (noisy leader position)."},
      {kC, "reference/x", "m", kF64, "Reference relative position x of (16) at t_k."},
      {kC, "reference/y", "m", kF64, "Reference relative position y of (16) at t_k."},
      {kC, "target/x", "m", kF64, "Formation target x in force at t_k (events only)."},
      {kC, "target/y", "m", kF64, "Formation target y in force at t_k (events only)."},
      {kC, "command/time", "s", kF64, "Time t_k at which command sample k was applied."},
      {kC, "command/speed", "m/s", kF64, "Speed command applied at step k, after the clamp onto (40)."},
      {kC, "command/turn_rate", "rad/s", kF64,
       "Turn-rate command applied at step k, after the clamp onto (40)."},
      {kC, "solver/solve_time_us", "us", kF64,
       "Wall time of the whole control step: blending, condensing, solve."},
      {kC, "solver/qp_time_us", "us", kF64, "Wall time of the solve alone."},
      {kC, "solver/iterations", "1", kI64,
       "Solver iterations of the step (NMPC: cost evaluations); 0 for a confirmed warm start."},
      {kC, "solver/status", "1", kI64,
       "Solver status code of the step, an index into status_names (0 = optimal)."},
      {kC, "solver/objective", "m^2", kF64,
       "Whole cost J of (39) at the solution, constants included; NaN on a failed solve."},
      {kC, "correction/x", "m", kF64, "Feedback correction e(k) of (37), x."},
      {kC, "correction/y", "m", kF64, "Feedback correction e(k) of (37), y."},
      {kC, "datalink/packet_arrived", "1", kI64,
       "1 when a packet from the leader arrived at sample t_k, else 0 (a datalink only)."},
      {kC, "datalink/age", "s", kF64,
       "Age at t_k of the leader state the follower holds: t_k minus its send time (a datalink "
       "only)."},
      {kC, "model_set/time", "s", kF64, "Time of each characteristic point (MMPC)."},
      {kC, "model_set/x", "m", kF64, "Relative x of each characteristic point (MMPC)."},
      {kC, "model_set/y", "m", kF64, "Relative y of each characteristic point (MMPC)."},
      {kC, "model_set/weights", "1", kF64,
       "Normalized model weights of the first transition at each step, one column per point."},
      {kF, "time", "s", kF64, "Sample time t_k = k dt of the state samples."},
      {kF, "separation/*", "m", kF64,
       "Distance between the two aircraft named after separation/ at each sample."},
      {kMc, "seed", "", kU64, "Noise seed of each run."},
      {kMc, "varied/*", "", kF64,
       "Drawn value of the varied key of each run (a choice: its value, or its index)."},
  });
  return table;
}

const DatasetSpec* find_dataset_spec(ResultGroup group, const std::string& path) {
  const DatasetSpec* pattern_match = nullptr;
  for (const DatasetSpec& spec : dataset_table()) {
    if (spec.group != group || !matches(spec.path, path)) continue;
    if (std::string(spec.path).find('*') == std::string::npos) return &spec;
    if (pattern_match == nullptr) pattern_match = &spec;
  }
  return pattern_match;
}

Dataset make_dataset(ResultGroup group, const std::string& path, std::vector<double> values,
                     int cols) {
  const DatasetSpec* spec = find_dataset_spec(group, path);
  if (spec == nullptr) {
    throw std::logic_error("result dataset '" + path +
                           "' has no row in the dataset table (sim/result_datasets.cpp)");
  }
  Dataset d;
  d.path = path;
  d.units = spec->units;
  d.values = std::move(values);
  d.cols = cols;
  d.description = spec->description;
  d.type = spec->type;
  return d;
}

std::map<std::string, NumberType> metric_types(ResultGroup group) {
  switch (group) {
    case ResultGroup::kController: {
      std::map<std::string, NumberType> types;
      for (const MetricSpec& m : metric_table()) {
        if (m.single_run && m.type != kF64) types[m.name] = m.type;
      }
      return types;
    }
    case ResultGroup::kFormation:
      return {{"num_followers", kI64}};
    case ResultGroup::kMonteCarlo:
      return {{"runs_requested", kI64}, {"runs_completed", kI64}, {"first_seed", kU64}};
  }
  return {};
}

}  // namespace formation
