#include "tacit/sim/scenario.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <utility>

#include "tacit/units.hpp"

namespace tacit::sim {

namespace {

// Robot centres must start at least this far inside the walls (half the body width);
// the ball at least its radius.
constexpr double kRobotWallMargin_m = 0.10;
constexpr double kBallWallMargin_m = 0.04;

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A scalar or a [lo, hi] pair, each finite and inside [lo_lim, hi_lim].
std::pair<double, double> read_range(const ConfigNode& node, const std::string& key, double lo_lim,
                                     double hi_lim, const std::string& what) {
  const YAML::Node n = node.yaml()[key];
  if (!n || n.IsNull()) node.fail(key, "missing");
  double lo = 0, hi = 0;
  if (n.IsScalar()) {
    lo = hi = node.get<double>(key);
  } else if (n.IsSequence() && n.size() == 2) {
    try {
      lo = n[0].as<double>();
      hi = n[1].as<double>();
    } catch (const YAML::Exception&) {
      node.fail(key, "expected a number or a [min, max] pair of numbers");
    }
  } else {
    node.fail(key, "expected a number or a [min, max] pair of numbers");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) node.fail(key, "must be finite");
  if (lo > hi) node.fail(key, "min " + fmt(lo) + " is greater than max " + fmt(hi));
  if (lo < lo_lim - 1e-9 || hi > hi_lim + 1e-9) {
    node.fail(key, "[" + fmt(lo) + ", " + fmt(hi) + "] is not inside [" + fmt(lo_lim) + ", " +
                       fmt(hi_lim) + "] (" + what + ")");
  }
  return {lo, hi};
}

StartRegion read_region(const ConfigNode& node, const FieldModel& field, double margin_m,
                        bool with_heading) {
  if (with_heading) {
    node.expect_only({"x", "y", "theta_deg"});
  } else {
    node.expect_only({"x", "y"});
  }
  const std::string what = "must lie inside the field, " + fmt(margin_m) + " m from the walls";
  StartRegion r;
  const double hx = field.half_length() - margin_m, hy = field.half_width() - margin_m;
  std::tie(r.x_min_m, r.x_max_m) = read_range(node, "x", -hx, hx, what);
  std::tie(r.y_min_m, r.y_max_m) = read_range(node, "y", -hy, hy, what);
  if (with_heading) {
    const auto [lo, hi] = read_range(node, "theta_deg", -360.0, 360.0, "degrees");
    r.theta_min_rad = units::deg_to_rad(lo);
    r.theta_max_rad = units::deg_to_rad(hi);
  }
  return r;
}

Team read_team(const ConfigNode& node, const std::string& key) {
  const auto name = node.get<std::string>(key);
  const auto team = parse_team(name);
  if (!team) node.fail(key, "must be 'blue' or 'yellow', got '" + name + "'");
  return *team;
}

int read_int(const ConfigNode& node, const std::string& key, int fallback, int lo, int hi) {
  const int v = node.has(key) ? node.get<int>(key) : fallback;
  if (v < lo || v > hi) {
    node.fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "], got " + std::to_string(v));
  }
  return v;
}

RobotNoise read_noise(const ConfigNode& n) {
  n.expect_only({"velocity_fraction", "odometry_fraction", "range_fraction", "bearing_deg",
                 "detection_probability", "speed_scale", "turn_bias_deg_per_m"});
  RobotNoise out;
  out.velocity_fraction = n.number_or("velocity_fraction", out.velocity_fraction, 0.0, 1.0);
  out.odometry_fraction = n.number_or("odometry_fraction", out.odometry_fraction, 0.0, 1.0);
  out.range_fraction = n.number_or("range_fraction", out.range_fraction, 0.0, 1.0);
  out.bearing_rad =
      units::deg_to_rad(n.number_or("bearing_deg", units::rad_to_deg(out.bearing_rad), 0.0, 90.0));
  out.detection_probability =
      n.number_or("detection_probability", out.detection_probability, 0.0, 1.0);
  out.speed_scale = n.number_or("speed_scale", out.speed_scale, 0.1, 2.0);
  out.turn_bias_rad_per_m = units::deg_to_rad(n.number_or(
      "turn_bias_deg_per_m", units::rad_to_deg(out.turn_bias_rad_per_m), -360.0, 360.0));
  return out;
}

std::string resolve_config_path(const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(shipped_path(p));
  return path.lexically_normal().string();
}

std::string read_robot_ref(const ConfigNode& n, const std::string& key, const Scenario& s) {
  const auto id = n.get<std::string>(key);
  if (s.robot_index(id) < 0) n.fail(key, "no robot '" + id + "' in this scenario");
  return id;
}

Evaluation read_evaluation(const ConfigNode& n, const Scenario& s) {
  n.expect_only({"parallel", "defend"});
  Evaluation e;
  if (const auto list = n.maybe_child("parallel")) {
    for (const ConfigNode& p : list->elements()) {
      p.expect_only({"robot", "reference", "distance_m", "tolerance_m"});
      ParallelEvaluation pe;
      pe.robot = read_robot_ref(p, "robot", s);
      pe.reference = read_robot_ref(p, "reference", s);
      if (pe.robot == pe.reference) p.fail("reference", "must differ from robot");
      pe.distance_m = p.number_or("distance_m", pe.distance_m, 0.0, 5.0);
      pe.tolerance_m = p.number_or("tolerance_m", pe.tolerance_m, 0.0, 5.0);
      e.parallel.push_back(pe);
    }
  }
  if (const auto list = n.maybe_child("defend")) {
    for (const ConfigNode& d : list->elements()) {
      d.expect_only({"robot", "tolerance_m"});
      DefendEvaluation de;
      de.robot = read_robot_ref(d, "robot", s);
      de.tolerance_m = d.number_or("tolerance_m", de.tolerance_m, 0.0, 5.0);
      e.defend.push_back(de);
    }
  }
  return e;
}

}  // namespace

Scenario Scenario::load(const std::string& path) {
  Scenario s = from_config(ConfigNode::load_file(path));
  s.file = path;
  return s;
}

Scenario Scenario::from_config(const ConfigNode& root) {
  root.expect_only({"name", "clock", "sensing", "control_period_s", "physics_substeps", "episodes",
                    "episode_timeout_s", "seed", "attacking_team", "command_timeout_s", "ball",
                    "robots", "objective", "evaluate", "camera", "secure", "truth_readers"});
  const FieldModel field = FieldModel::standard();
  Scenario s;
  s.file = root.file();

  s.name = root.get<std::string>("name");
  if (s.name.empty()) root.fail("name", "must not be empty");

  const auto clock = root.get<std::string>("clock");
  if (clock == "lockstep") {
    s.clock = ClockMode::kLockstep;
  } else if (clock == "realtime") {
    s.clock = ClockMode::kRealTime;
  } else {
    root.fail("clock", "must be 'lockstep' or 'realtime', got '" + clock + "'");
  }

  const auto sensing = root.get_or<std::string>("sensing", "detections");
  if (sensing == "detections") {
    s.sensing = SensingMode::kDetections;
  } else if (sensing == "camera") {
    s.sensing = SensingMode::kCamera;
  } else {
    root.fail("sensing", "must be 'detections' or 'camera', got '" + sensing + "'");
  }
  if (auto c = root.maybe_child("camera")) {
    c->expect_only({"pixel_noise", "exposure_s"});
    s.camera.pixel_noise = c->number_or("pixel_noise", s.camera.pixel_noise, 0.0, 100.0);
    s.camera.exposure_s = c->number_or("exposure_s", s.camera.exposure_s, 0.0, 0.1);
  }

  s.control_period_s = root.number_or("control_period_s", s.control_period_s, 0.001, 10.0);
  s.physics_substeps = read_int(root, "physics_substeps", s.physics_substeps, 1, 1000);
  s.episodes = read_int(root, "episodes", s.episodes, 1, 10000000);
  s.truth_readers = read_int(root, "truth_readers", s.truth_readers, 0, 64);
  s.episode_timeout_s = root.number("episode_timeout_s", 0.001, 1.0e6);
  const auto seed = root.get<long long>("seed");
  if (seed < 0) root.fail("seed", "must be a non-negative integer");
  s.seed = static_cast<std::uint64_t>(seed);
  s.attacking_team = root.has("attacking_team") ? read_team(root, "attacking_team") : Team::kBlue;
  s.command_timeout_s = root.number_or("command_timeout_s", s.command_timeout_s, 0.001, 60.0);
  const auto objective = root.get_or<std::string>("objective", "score");
  if (objective == "score") {
    s.objective = Objective::kScore;
  } else if (objective == "reach_ball") {
    s.objective = Objective::kReachBall;
  } else if (objective == "pass_obstacle") {
    s.objective = Objective::kPassObstacle;
  } else if (objective == "reach_sideline") {
    s.objective = Objective::kReachSideline;
  } else {
    root.fail("objective", "must be score, reach_ball, pass_obstacle or reach_sideline, got '" +
                               objective + "'");
  }

  s.secure = root.get_or<bool>("secure", false);

  const ConfigNode ball = root.child("ball");
  ball.expect_only({"start", "kick_speed_mps", "pass_speed_mps"});
  s.ball_start = read_region(ball.child("start"), field, kBallWallMargin_m, false);
  s.ball_kick_speed_mps = ball.number_or("kick_speed_mps", s.ball_kick_speed_mps, 0.0, 10.0);
  s.ball_pass_speed_mps = ball.number_or("pass_speed_mps", s.ball_pass_speed_mps, 0.0, 10.0);

  const ConfigNode robots = root.child("robots");
  const std::vector<ConfigNode> list = robots.elements();
  if (list.empty()) root.fail("robots", "must list at least one robot");
  if (list.size() > 15) root.fail("robots", "at most 15 robots are supported");
  std::set<std::string> ids;
  for (const ConfigNode& r : list) {
    r.expect_only({"id", "team", "config", "start", "noise"});
    RobotSpec spec;
    spec.id = r.get<std::string>("id");
    if (!valid_id(spec.id)) r.fail("id", "must be non-empty and match [a-z0-9_]+");
    if (!ids.insert(spec.id).second) r.fail("id", "duplicate robot id '" + spec.id + "'");
    spec.team = read_team(r, "team");
    const auto config = r.get<std::string>("config");
    if (config.empty()) r.fail("config", "must not be empty");
    spec.config = resolve_config_path(config);
    spec.start = read_region(r.child("start"), field, kRobotWallMargin_m, true);
    if (const auto noise = r.maybe_child("noise")) spec.noise = read_noise(*noise);
    s.robots.push_back(std::move(spec));
  }
  if (const auto evaluate = root.maybe_child("evaluate"))
    s.evaluate = read_evaluation(*evaluate, s);
  return s;
}

int Scenario::robot_index(const std::string& id) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::uint64_t episode_seed(std::uint64_t run_seed, std::uint32_t episode) {
  std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(episode) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace tacit::sim
