// The schema table (scenario_schema.hpp): every key of the scenario file, section by section in
// file order, with its metadata and, for plain keys, its reader and printer.

#include <array>
#include <cstdint>
#include <limits>
#include <utility>

#include "formation/io/scenario_fields.hpp"
#include "formation/io/scenario_schema.hpp"
#include "formation/io/scenario_values.hpp"
#include "formation/mpc/controller_kind.hpp"

namespace formation::scenario_schema {

using yaml::Node;
using namespace factories;  // number, angle, integer, ... (scenario_fields.hpp)

std::string SchemaKey::expected() const {
  if (number_range != nullptr) return expected_text(*number_range, integer);
  return type;
}

// --- The table -----------------------------------------------------------------------------------

const Fields<LeaderSegment>& segment_fields() {
  using S = LeaderSegment;
  static const Fields<S> fields = [] {
    Field<S> speed = with_default(number<S>("speed", nullptr, "speed_mps", "m/s", S::kSpeedRange,
                                            "new leader speed from the segment's start"),
                                  "unchanged");
    const std::string expected = speed.key.expected();
    speed.read = [expected](const Node& node, const std::string& path, double, S& out) {
      out.speed_mps = read_number(node, path, expected);
    };
    speed.print = [](const S& s) -> std::optional<std::string> {
      if (!s.speed_mps) return std::nullopt;
      return print_number(*s.speed_mps);
    };
    return finish<S>({
        required(number<S>("duration", &S::duration_s, "duration_s", "s", S::kDurationRange,
                           "length of the segment")),
        angle<S>("turn_rate", &S::turn_rate_rps, "turn_rate_rps", "rad/s",
                 "leader's constant turn rate in it"),
        speed,
    });
  }();
  return fields;
}

const Fields<LeaderSettings>& leader_fields() {
  using S = LeaderSettings;
  static const Fields<S> fields = finish<S>({
      point<S>("position", &S::position_m, "position_m", "m",
               "initial position (world frame, x east, y north)"),
      angle<S>("heading", &S::heading_rad, "heading_rad", "rad",
               "initial heading, from the x axis"),
      required(
          number<S>("speed", &S::speed_mps, "speed_mps", "m/s", S::kSpeedRange, "initial speed")),
      list<S>("path", segment_schema(), "[] (straight)",
              "segments flown in order; straight after the last"),
  });
  return fields;
}

const Fields<FollowerSettings>& follower_fields() {
  using S = FollowerSettings;
  static const Fields<S> fields = [] {
    const auto optional_point = [](std::string name, std::optional<Eigen::Vector2d> S::*member,
                                   const char* member_name, std::string default_value,
                                   std::string description) {
      Field<S> f = special<S>(
          std::move(name), "[x, y]", "m", std::move(default_value), "", std::move(description),
          {std::string(member_name) + "[0]", std::string(member_name) + "[1]", member_name});
      f.read = [member](const Node& node, const std::string& path, double scale, S& out) {
        out.*member = read_vec2(node, path, scale);
      };
      f.print = [member](const S& value) -> std::optional<std::string> {
        if (!(value.*member)) return std::nullopt;
        return print_pair(*(value.*member));
      };
      return f;
    };
    return finish<S>({
        optional_point("relative", &S::relative_m, "relative_m", "required unless position",
                       "initial position relative to the leader, in the leader's track frame"),
        optional_point("position", &S::position_m, "position_m", "required unless relative",
                       "initial position in the world frame"),
        with_default(angle<S>("heading", &S::heading_rad, "heading_rad", "rad", "initial heading"),
                     "leader.heading"),
        with_range(with_default(number<S>("speed", &S::speed_mps, "speed_mps", "m/s",
                                          LeaderSettings::kSpeedRange, "initial speed"),
                                "leader.speed"),
                   "> 0, within limits.speed"),
    });
  }();
  return fields;
}

const Fields<FollowerSpec>& followers_item_fields() {
  using S = FollowerSpec;
  static const Fields<S> fields = [] {
    // The initial-state keys are the single follower's, applied to `initial`.
    Fields<S> out;
    Field<S> name =
        required(special<S>("name", "string", "", "", S::name_rule() + "; unique; not leader",
                            "the follower's name (its result group)", {"name"}));
    name.read = [](const Node& node, const std::string& path, double, S& spec) {
      spec.name = read_string(node, path);
    };
    name.print = [](const S& spec) -> std::optional<std::string> { return print_text(spec.name); };
    out.push_back(name);
    for (const Field<FollowerSettings>& single : follower_fields()) {
      Field<S> f;
      f.key = single.key;
      for (const std::string& member : single.members) f.members.push_back("initial." + member);
      const auto read = single.read;
      const auto print = single.print;
      f.read = [read](const Node& node, const std::string& path, double scale, S& spec) {
        read(node, path, scale, spec.initial);
      };
      f.print = [print](const S& spec) { return print(spec.initial); };
      if (f.key.name == "speed") f.key.range = "> 0, within its limits.speed";
      out.push_back(f);
    }
    out.push_back(
        with_default(point<S>("target", &S::target_m, "target_m", "m",
                              "its target (x_c, y_c): where it flies relative to the leader"),
                     "formation.target"));
    out.push_back(section<S>("limits", limits_schema(), "the scenario's limits",
                             "its own limits, merged key by key over the scenario's"));
    return finish<S>(out);
  }();
  return fields;
}

const Fields<Scenario>& formation_fields() {
  using S = Scenario;
  static const Fields<S> fields = {
      with_default(point<S>("target", &S::target_m, "target_m", "m",
                            "target (x_c, y_c) relative to the leader, in its track frame"),
                   "required with follower"),
  };
  return fields;
}

const Fields<FormationEvent>& event_fields() {
  using S = FormationEvent;
  static const Fields<S> fields = [] {
    Field<S> follower =
        special<S>("follower", "string", "", "the follower (single form)", "a follower's name",
                   "which follower gets the new target", {"follower"});
    follower.read = [](const Node& node, const std::string& path, double, S& e) {
      e.follower = read_string(node, path);
    };
    follower.print = [](const S& e) -> std::optional<std::string> {
      return print_text(e.follower);
    };
    return Fields<S>{
        with_range(required(number<S>("time", &S::time_s, "time_s", "s", S::kTimeRange,
                                      "from the first sample at or after it")),
                   ">= 0, < duration"),
        follower,
        required(point<S>("target", &S::target_m, "target_m", "m", "the new target")),
    };
  }();
  return fields;
}

const Fields<ReferenceSettings>& reference_fields() {
  using S = ReferenceSettings;
  static const Fields<S> fields = finish<S>({
      number<S>("xi", &S::xi, "xi", "1/s", S::kXiRange,
                "decay rate of the reference trajectory (16)"),
  });
  return fields;
}

const Fields<LimitsSettings>& limits_fields() {
  using S = LimitsSettings;
  static const Fields<S> fields = finish<S>({
      interval<S>("speed", &S::speed_min_mps, "speed_min_mps", &S::speed_max_mps, "speed_max_mps",
                  "m/s", "commanded speed band (40)"),
      [] {
        Field<S> f = interval<S>("turn_rate", &S::turn_rate_min_rps, "turn_rate_min_rps",
                                 &S::turn_rate_max_rps, "turn_rate_max_rps", "rad/s",
                                 "commanded turn-rate band (40)");
        f.key.angle = true;
        return f;
      }(),
      number<S>("speed_step", &S::speed_step_mps, "speed_step_mps", "m/s", S::kSpeedStepRange,
                "largest speed change per sample (40)"),
  });
  return fields;
}

const Fields<MpcSettings>& mpc_fields() {
  using S = MpcSettings;
  static const Fields<S> fields = finish<S>({
      integer<S>("horizon", &S::horizon, "horizon", "samples", S::kHorizonRange,
                 "prediction horizon N"),
      number<S>("lambda_speed", &S::lambda_speed, "lambda_speed", "", S::kLambdaRange,
                "weight lambda_1 of the speed change in the cost (39)"),
      number<S>("lambda_turn", &S::lambda_turn, "lambda_turn", "", S::kLambdaRange,
                "weight lambda_2 of the squared turn rate in the cost (39)"),
      number<S>("e_max", &S::e_max_m, "e_max_m", "m", S::kEMaxRange,
                "E_max of the fuzzy weights (32)"),
      choice<S>("model_axis", &S::model_axis, "model_axis",
                std::array<ModelAxis, 3>{ModelAxis::kAuto, ModelAxis::kX, ModelAxis::kY},
                "reference axis the characteristic points are computed on"),
      choice<S>("smpc_point", &S::smpc_point, "smpc_point",
                std::array<SmpcPoint, 2>{SmpcPoint::kTarget, SmpcPoint::kInitial},
                "linearization point of the single-model MPC"),
      choice<S>("solver", &S::solver, "solver",
                std::array<SolverKind, 2>{SolverKind::kActiveSet, SolverKind::kNlopt},
                "QP backend"),
      integer<S>("max_models", &S::max_models, "max_models", "", S::kMaxModelsRange,
                 "most characteristic points (models) of an MMPC"),
      integer<S>("qp_max_iterations", &S::qp_max_iterations, "qp_max_iterations", "",
                 S::kIterationsRange, "iteration cap of the QP backend"),
      boolean<S>("warm_start", &S::warm_start, "warm_start",
                 "start each QP from the previous step's active set"),
      choice<S>("schedule", &S::schedule, "schedule",
                std::array<Schedule, 2>{Schedule::kTime, Schedule::kState},
                "what MMPC's weights follow: the reference's time (32) or the predicted state"),
      choice<S>("qp_formulation", &S::qp_formulation, "qp_formulation",
                std::array<QpFormulation, 3>{QpFormulation::kAuto, QpFormulation::kCondensed,
                                             QpFormulation::kStructured},
                "SMPC/MMPC/AMPC QP: dense condensed, stage-structured (Riccati), or auto by N"),
      choice<S>("nmpc_solver", &S::nmpc_solver, "nmpc_solver",
                std::array<NmpcSolver, 3>{NmpcSolver::kSqp, NmpcSolver::kRti, NmpcSolver::kSlsqp},
                "NMPC: Gauss-Newton SQP to convergence, one SQP iteration per step, or NLopt SLSQP"),
      integer<S>("nmpc_max_iterations", &S::nmpc_max_iterations, "nmpc_max_iterations", "",
                 S::kMaxIterationsRange, "NMPC: SQP iterations (sqp) or cost evaluations (slsqp) per step"),
      number<S>("nmpc_max_time", &S::nmpc_max_time_s, "nmpc_max_time_s", "s", S::kMaxTimeRange,
                "NMPC: wall-clock cap per step (0 = none)"),
      number<S>("nmpc_tolerance", &S::nmpc_tolerance, "nmpc_tolerance", "", S::kToleranceRange,
                "NMPC: relative tolerance on the inputs (xtol_rel)"),
  });
  return fields;
}

const Fields<PlantSettings>& plant_fields() {
  using S = PlantSettings;
  static const Fields<S> fields = finish<S>({
      number<S>("speed_time_constant", &S::speed_time_constant_s, "speed_time_constant_s", "s",
                S::kTimeConstantRange, "follower's airspeed autopilot lag T_v (0 = none)"),
      number<S>("turn_rate_time_constant", &S::turn_rate_time_constant_s,
                "turn_rate_time_constant_s", "s", S::kTimeConstantRange,
                "follower's yaw-rate autopilot lag T_w (0 = none)"),
      point<S>("wind", &S::wind_mps, "wind_mps", "m/s",
               "constant wind carrying both aircraft (world frame)"),
  });
  return fields;
}

const Fields<SensorSettings>& sensors_fields() {
  using S = SensorSettings;
  static const Fields<S> fields = finish<S>({
      number<S>(
          "leader_position_noise", &S::leader_position_noise_m, "leader_position_noise_m", "m",
          S::kNoiseRange,
          "amplitude a of the uniform noise in [-a, a] on each axis of the leader's position"),
  });
  return fields;
}

const Fields<MetricsSettings>& metrics_fields() {
  using S = MetricsSettings;
  static const Fields<S> fields = finish<S>({
      number<S>("settle_tolerance", &S::settle_tolerance_m, "settle_tolerance_m", "m",
                S::kSettleToleranceRange,
                "formation error within which the follower counts as settled"),
      number<S>("steady_window", &S::steady_window_s, "steady_window_s", "s", S::kSteadyWindowRange,
                "final window of the steady-state RMS error"),
      number<S>("settle_hold", &S::settle_hold_s, "settle_hold_s", "s", S::kSettleHoldRange,
                "settled only if the error stays within settle_tolerance this long before the end"),
  });
  return fields;
}

const Fields<Scenario>& top_fields() {
  using S = Scenario;
  static const Fields<S> fields = [] {
    Field<S> name = special<S>("name", "string", "", "the file name without extension", "",
                               "the scenario's name (the default result file name)", {"name"});
    name.read = [](const Node& node, const std::string& path, double, S& s) {
      s.name = read_string(node, path);
    };
    name.print = [](const S& s) -> std::optional<std::string> { return print_text(s.name); };
    Field<S> description =
        special<S>("description", "string", "", "\"\"", "", "free text", {"description"});
    description.read = [](const Node& node, const std::string& path, double, S& s) {
      s.description = read_string(node, path);
    };
    description.print = [](const S& s) -> std::optional<std::string> {
      return yaml::quote(s.description);
    };
    Field<S> seed =
        special<S>("seed", "integer", "", "1",
                   "in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]",
                   "seed of the leader-position noise (std::mt19937_64)", {"seed"});
    seed.read = [](const Node& node, const std::string& path, double, S& s) {
      s.seed = read_uint64(node, path);
    };
    seed.print = [](const S& s) -> std::optional<std::string> { return std::to_string(s.seed); };
    Field<S> controllers = special<S>("controllers", "list of names", "", "[smpc, mmpc]",
                                      "each once, of " + controller_name_list(),
                                      "the controllers flown, in order", {"controllers"});
    controllers.print = [](const S& s) -> std::optional<std::string> {
      std::string text = "[";
      for (std::size_t i = 0; i < s.controllers.size(); ++i) {
        text += (i == 0 ? "" : ", ") + print_text(s.controllers[i]);
      }
      return text + "]";
    };
    return finish<S>({
        name,
        description,
        special<S>("include", "path or list of paths", "", "none", "",
                   "files merged under this one in order (later wins; relative to this file)"),
        with_range(required(number<S>("duration", &S::duration_s, "duration_s", "s",
                                      S::kDurationRange, "simulated time")),
                   "> 0, a multiple of dt, at most " +
                       std::to_string(static_cast<long long>(S::kMaxSteps)) + " steps"),
        number<S>("dt", &S::dt_s, "dt_s", "s", S::kDtRange, "sampling period"),
        seed,
        section<S>("leader", leader_schema(), "", "the leader's initial state and program"),
        section<S>("follower", follower_schema(), "required unless followers",
                   "the single follower's initial state"),
        list<S>("followers", followers_item_schema(), "instead of follower",
                "several followers, each with a name"),
        section<S>("formation", formation_schema(), "", "the formation's common target"),
        list<S>("events", event_schema(), "[] (none)", "new targets at given times"),
        section<S>("reference", reference_schema(), "", "the reference trajectory (16)"),
        section<S>("limits", limits_schema(), "", "input constraints (40)"),
        section<S>("mpc", mpc_schema(), "", "the controllers' settings"),
        section<S>("plant", plant_schema(), "",
                   "model mismatch of the follower's simulated airframe"),
        section<S>("sensors", sensors_schema(), "", "the leader-position sensor"),
        section<S>("metrics", metrics_schema(), "", "how runs are scored"),
        section<S>("monte_carlo", monte_carlo_schema(), "",
                   "many paired runs in one process (docs/monte-carlo.md)"),
        section<S>("estimator", estimator_schema(), "kind: none",
                   "Kalman filter on the leader's broadcast, every follower (docs/model.md)"),
        section<S>("datalink", datalink_schema(), "ideal",
                   "delay and burst losses of the leader's broadcast, each follower its own"),
        controllers,
    });
  }();
  return fields;
}

#define FORMATION_SCHEMA_OF(section)                            \
  const SchemaMap& section##_schema() {                         \
    static const SchemaMap map = schema_of(section##_fields()); \
    return map;                                                 \
  }
FORMATION_SCHEMA_OF(leader)
FORMATION_SCHEMA_OF(segment)
FORMATION_SCHEMA_OF(follower)
FORMATION_SCHEMA_OF(followers_item)
FORMATION_SCHEMA_OF(formation)
FORMATION_SCHEMA_OF(event)
FORMATION_SCHEMA_OF(reference)
FORMATION_SCHEMA_OF(limits)
FORMATION_SCHEMA_OF(mpc)
FORMATION_SCHEMA_OF(plant)
FORMATION_SCHEMA_OF(sensors)
FORMATION_SCHEMA_OF(metrics)
#undef FORMATION_SCHEMA_OF

const SchemaMap& scenario_schema() {
  static const SchemaMap map = schema_of(top_fields());
  return map;
}

}  // namespace formation::scenario_schema
