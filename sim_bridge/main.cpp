// tacit-sim: the robots' stand-in. Speaks exactly a robot bridge's topics (sensing out,
// commands in) plus the referee's (truth, game state, control). Physics and referee live
// in tacit_sim, stepped with the robots' sensing by tacit_stepper; this file only moves
// samples and keeps the clock.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <optional>
#include <thread>

#include "tacit/contract/cli.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/contract/shell.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/stepper.hpp"

namespace {

using namespace tacit;
using namespace tacit::contract::shell;

struct EpisodeResult {
  std::uint32_t episode = 0;
  std::uint64_t seed = 0;
  sim::EpisodeOutcome outcome = sim::EpisodeOutcome::kRunning;
  double time_s = 0;
  int collisions = 0;
  bool reset = false;  // ended by a reset request, not by the referee
};

const char* outcome_name(sim::EpisodeOutcome o) {
  switch (o) {
    case sim::EpisodeOutcome::kRunning:
      return "aborted";
    case sim::EpisodeOutcome::kGoalFor:
      return "goal";
    case sim::EpisodeOutcome::kGoalAgainst:
      return "own_goal";
    case sim::EpisodeOutcome::kTimeout:
      return "timeout";
    case sim::EpisodeOutcome::kFailed:
      return "failed";
  }
  return "?";
}

class SimBridge {
 public:
  SimBridge(const sim::Scenario& scenario, contract::Participant& participant,
            bool score_localisation)
      : participant_(participant),
        scenario_(scenario),
        stepper_(FieldModel::standard(), scenario),
        truth_out_(participant.writer(topics::kSimTruth)),
        game_out_(participant.writer(topics::kGameState)),
        control_in_(participant.reader(topics::kSimControl)),
        pose_in_(score_localisation ? participant.reader(topics::kTeamPose) : nullptr),
        status_in_(participant.reader(topics::kAgentStatus)) {
    for (const auto& r : scenario.robots) {
      sensing_out_.push_back(participant.writer(topics::kSensing, r.id));
      cmd_in_.push_back(participant.reader(topics::kCommand, r.id));
      waiter_.attach(*cmd_in_.back());
    }
    waiter_.attach(*control_in_);
    if (stepper_.has_camera()) {
      // One small frame at a time: OpenCV's thread pool (the motion blur) costs more CPU than
      // it saves, on cores the agents need.
      cv::setNumThreads(0);
    }
    last_cmd_.resize(scenario.robots.size());
    last_cmd_time_.resize(scenario.robots.size(), Clock::time_point{});
    answered_.resize(scenario.robots.size(), false);
  }

  // Runs every episode; returns the results.
  std::vector<EpisodeResult> run(int episodes, std::uint64_t seed) {
    std::vector<EpisodeResult> results;
    const auto started = Clock::now();
    double sim_time = 0;
    warm_up(sim::episode_seed(seed, 0));
    for (std::uint32_t e = 0;
         e < static_cast<std::uint32_t>(episodes) && !contract::shutdown_requested() && !stop_;
         ++e) {
      if (controlled_ && !wait_for_reset(e)) break;
      EpisodeResult r;
      r.episode = e;
      r.seed = reset_seed_ ? *reset_seed_ : sim::episode_seed(seed, e);
      reset_seed_.reset();
      // Each episode starts on a tick number no earlier one used: not the tick a reset cut,
      // nor the one of the last truth of an episode that ended, which a trainer may already
      // have answered. So no answer (a command, a teammate's pose) for an earlier episode can
      // pass for one of this episode's.
      if (e > 0) ++tick_;
      stepper_.reset_episode(r.seed);
      publish_game(r, msg::PHASE_RUNNING, "kick-off");
      r.outcome = scenario_.clock == sim::ClockMode::kLockstep ? run_lockstep(r) : run_realtime(r);
      r.reset = r.outcome == sim::EpisodeOutcome::kRunning && reset_seed_.has_value();
      r.time_s = stepper_.world().episode_time_s();
      r.collisions = stepper_.world().collisions();
      sim_time += r.time_s;
      if (r.outcome == sim::EpisodeOutcome::kGoalFor) ++score_for_;
      if (r.outcome == sim::EpisodeOutcome::kGoalAgainst) ++score_against_;
      publish_game(
          r,
          r.outcome == sim::EpisodeOutcome::kTimeout || r.outcome == sim::EpisodeOutcome::kFailed
              ? msg::PHASE_TIMEOUT
              : msg::PHASE_GOAL,
          outcome_name(r.outcome));
      spdlog::info("episode {} seed {}: {} after {:.1f} s, {} collisions", e, r.seed,
                   r.reset ? "reset" : outcome_name(r.outcome), r.time_s, r.collisions);
      results.push_back(r);
      if (r.outcome == sim::EpisodeOutcome::kRunning && !r.reset) break;  // aborted
    }
    wall_s_ = std::chrono::duration<double>(Clock::now() - started).count();
    sim_s_ = sim_time;
    EpisodeResult last = results.empty() ? EpisodeResult{} : results.back();
    publish_game(last, msg::PHASE_FINISHED, "finished");
    return results;
  }

  bool stopped_on_request() const { return stop_; }
  // Waits until every reader has the last game state, at most `timeout`; false if one has not.
  bool flush_game_state(std::chrono::milliseconds timeout) { return game_out_.flush(timeout); }
  // Controlled mode: every episode starts on a reset request from sim/control (an
  // evaluation chooses the seeds); the sim waits for it between episodes.
  void set_controlled(bool controlled) { controlled_ = controlled; }
  double realtime_factor() const { return wall_s_ > 0 ? sim_s_ / wall_s_ : 0; }
  double sim_seconds() const { return sim_s_; }
  double wall_seconds() const { return wall_s_; }
  std::uint64_t rejected() const {
    std::uint64_t n = control_in_->rejected();
    for (const auto& c : cmd_in_) n += c->rejected();
    return n;
  }

 private:
  // Lockstep runs are deterministic only if no early pose is lost to discovery. Before the
  // first episode the team plays a throw-away episode until every agent reports all its
  // teammates in its world model (every pose path works), then the real episodes start.
  void warm_up(std::uint64_t seed) {
    if (scenario_.clock != sim::ClockMode::kLockstep) return;
    EpisodeResult warm;
    warm.episode = kWarmUpEpisode;
    warm.seed = seed;
    stepper_.reset_episode(seed);
    std::vector<int> expected(scenario_.robots.size(), 0), known(scenario_.robots.size(), -1);
    for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
      for (const auto& other : scenario_.robots) {
        expected[i] += other.team == scenario_.robots[i].team && other.id != scenario_.robots[i].id;
      }
    }
    // The agents learn the roster (whom to wait for) and the clock from the game state; it is
    // acknowledged by every reader before the first episode (below).
    publish_game(warm, msg::PHASE_RUNNING, "warm-up");
    const auto started = Clock::now();
    for (int ticks = 0;; ++ticks) {
      status_in_->take([&](const msg::AgentStatus& st) {
        const int i = scenario_.robot_index(st.robot_id());
        if (i >= 0) known[static_cast<std::size_t>(i)] = st.teammates_known();
      });
      const bool trainer_hears = truth_out_.matched() >= scenario_.truth_readers;
      if (ticks >= 3 && known == expected && trainer_hears) break;
      if (Clock::now() - started > std::chrono::seconds(10) || tick_ + 1 >= kFirstEpisodeTick) {
        spdlog::warn("warm-up: {} after 10 s ({} ticks); going on",
                     known != expected
                         ? "not every agent sees its whole team"
                         : "fewer readers of the truth than the scenario's truth_readers",
                     tick_);
        break;
      }
      run_lockstep(warm, /*max_ticks=*/1);
      if (contract::shutdown_requested() || stop_) return;
    }
    spdlog::debug("warm-up done after {} ticks", tick_);
    participant_.close(status_in_);  // only the warm-up needs the agents' status
    if (!flush_game_state(std::chrono::milliseconds(5000))) {
      spdlog::warn("warm-up: the game state is not acknowledged by every reader after 5 s");
    }
    // How long the warm-up took depends on discovery, not on the seed: the episodes start at
    // the same tick whatever it was, so their stamps are the same run to run.
    tick_ = kFirstEpisodeTick;
  }

  // Returns false when the run must end instead (shutdown).
  bool wait_for_reset(std::uint32_t episode) {
    EpisodeResult waiting;
    waiting.episode = episode;
    publish_game(waiting, msg::PHASE_WAITING, "waiting for reset");
    while (!reset_seed_ && !stop_ && !contract::shutdown_requested()) {
      waiter_.wait(std::chrono::microseconds(50000));
      take_commands(std::nullopt);  // late answers: drop them
      handle_control();
    }
    return reset_seed_.has_value() && !stop_;
  }

  sim::EpisodeOutcome run_lockstep(const EpisodeResult& r, int max_ticks = -1) {
    constexpr auto kResend = std::chrono::milliseconds(40);
    constexpr auto kWarnAfter = std::chrono::seconds(5);
    while (!contract::shutdown_requested() && !stop_) {
      publish_sensing(r);
      std::fill(answered_.begin(), answered_.end(), false);
      auto asked = Clock::now();
      const auto first_asked = asked;
      bool warned = false;
      while (!all_answered()) {
        waiter_.wait(std::chrono::microseconds(5000));
        if (contract::shutdown_requested() || stop_) return sim::EpisodeOutcome::kRunning;
        take_commands(tick_);
        if (handle_control()) return sim::EpisodeOutcome::kRunning;
        const auto now = Clock::now();
        if (!all_answered() && now - asked > kResend) {
          resend_sensing();
          asked = now;
        }
        if (!warned && now - first_asked > kWarnAfter) {
          spdlog::warn("tick {}: still waiting for {}", tick_, missing());
          warned = true;
        }
      }
      score_estimates();
      for (std::size_t i = 0; i < last_cmd_.size(); ++i) stepper_.set_command(i, last_cmd_[i]);
      const auto outcome = stepper_.step();
      ++tick_;
      publish_truth(r);
      if (outcome != sim::EpisodeOutcome::kRunning) return outcome;
      if (max_ticks > 0 && --max_ticks == 0) break;
    }
    return sim::EpisodeOutcome::kRunning;
  }

  sim::EpisodeOutcome run_realtime(const EpisodeResult& r) {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(scenario_.control_period_s));
    const auto stale = std::chrono::duration<double>(scenario_.command_timeout_s);
    auto next = Clock::now();
    while (!contract::shutdown_requested() && !stop_) {
      publish_sensing(r);
      next += period;
      while (Clock::now() < next) {
        waiter_.wait(std::chrono::duration_cast<std::chrono::microseconds>(next - Clock::now()));
        take_commands(std::nullopt);
        if (handle_control()) return sim::EpisodeOutcome::kRunning;
        if (contract::shutdown_requested()) return sim::EpisodeOutcome::kRunning;
      }
      const auto now = Clock::now();
      for (std::size_t i = 0; i < last_cmd_.size(); ++i) {
        // A robot whose commands went stale stands still at once.
        if (now - last_cmd_time_[i] < stale) {
          stepper_.set_command(i, last_cmd_[i]);
        } else {
          stepper_.halt(i);
        }
      }
      const auto outcome = stepper_.step();
      ++tick_;
      publish_truth(r);
      if (outcome != sim::EpisodeOutcome::kRunning) return outcome;
    }
    return sim::EpisodeOutcome::kRunning;
  }

  void publish_sensing(const EpisodeResult& r) {
    stepper_.sense();
    for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
      const sim::SensingFrame& f = stepper_.frame(i);
      msg::RobotSensing& s = sensing_[i];
      // The image's buffer outlives the sample: the camera renders into it in place.
      std::vector<std::uint8_t> pixels = std::move(s.image().data());
      s = msg::RobotSensing{};
      s.image().data() = std::move(pixels);
      s.robot_id(scenario_.robots[i].id);
      s.tick(tick_);
      s.stamp(static_cast<double>(tick_) * scenario_.control_period_s);
      s.episode(r.episode);
      s.episode_seed(r.seed);
      s.odom().dx(f.odometry.x);
      s.odom().dy(f.odometry.y);
      s.odom().dtheta(f.odometry.theta);
      s.head_pan(static_cast<float>(f.head_pan_rad));
      s.holding_ball(f.holding_ball);
      if (stepper_.has_camera()) {
        render_camera(i, s);
        sensing_out_[i].write(s);
        continue;
      }
      for (std::size_t k = 0; k < f.landmark_count; ++k) {
        msg::LandmarkDetection d;
        d.landmark_id(static_cast<std::uint16_t>(f.landmarks[k].landmark_id));
        d.bearing(static_cast<float>(f.landmarks[k].bearing_rad));
        d.range(static_cast<float>(f.landmarks[k].range_m));
        s.landmarks().push_back(d);
      }
      for (std::size_t k = 0; k < f.object_count; ++k) {
        msg::ObjectDetection d;
        d.kind(static_cast<std::uint8_t>(f.objects[k].kind));
        d.team(static_cast<std::uint8_t>(f.objects[k].team));
        d.bearing(static_cast<float>(f.objects[k].bearing_rad));
        d.range(static_cast<float>(f.objects[k].range_m));
        s.objects().push_back(d);
      }
      sensing_out_[i].write(s);
    }
  }

  // `sensing: camera`: what robot i's camera sees replaces the ready-made detections.
  void render_camera(std::size_t i, msg::RobotSensing& s) {
    auto& image = s.image();
    const CameraModel& cam = *stepper_.camera_model();
    image.data().resize(static_cast<std::size_t>(cam.width_px * cam.height_px * 3));
    cv::Mat frame(cam.height_px, cam.width_px, CV_8UC3, image.data().data());
    stepper_.render(i, frame);
    image.width(static_cast<std::uint16_t>(frame.cols));
    image.height(static_cast<std::uint16_t>(frame.rows));
    image.encoding(msg::IMAGE_ENCODING_BGR8);
  }

  void resend_sensing() {
    for (std::size_t i = 0; i < sensing_out_.size(); ++i) {
      if (!answered_[i]) sensing_out_[i].write(sensing_[i]);
    }
  }

  void take_commands(std::optional<std::uint64_t> tick) {
    const auto now = Clock::now();
    for (std::size_t i = 0; i < cmd_in_.size(); ++i) {
      cmd_in_[i]->take(
          [&](const msg::MotionCommand& c) {
            if (c.robot_id() != scenario_.robots[i].id) return;  // not this robot's
            if (tick && c.tick() != *tick) return;               // late answer to an old tick
            last_cmd_[i] = sim::Command{c.forward(), c.strafe(), c.turn(),
                                        static_cast<sim::Action>(c.action())};
            last_cmd_time_[i] = now;
            answered_[i] = true;
          },
          [&](const msg::MotionCommand& c) {
            // Out of range (counted by the reader): never acted on. In lockstep it is still
            // the robot's answer to the tick, so the robot stands for it rather than the run
            // waiting for ever for a valid one.
            if (!tick || c.robot_id() != scenario_.robots[i].id || c.tick() != *tick) return;
            last_cmd_[i] = sim::Command{};
            last_cmd_time_[i] = now;
            answered_[i] = true;
            if (invalid_answers_++ % 100 == 0) {
              spdlog::warn("tick {}: {}'s command is out of range: it stands this tick ({} so far)",
                           *tick, c.robot_id(), invalid_answers_);
            }
          });
    }
  }

  // Returns true when the current episode must end now (reset or shutdown requested).
  bool handle_control() {
    bool end = false;
    control_in_->take([&](const msg::SimControl& c) {
      if (c.command() == msg::SIM_SHUTDOWN) {
        spdlog::info("sim control: shutdown");
        stop_ = true;
        end = true;
      } else if (c.command() == msg::SIM_RESET) {
        // A request asked again (its sender did not hear the kick-off yet) is not a new one.
        if (last_reset_ && last_reset_->first == c.request_id() &&
            last_reset_->second == c.seed()) {
          spdlog::debug("sim control: reset {} again: already done", c.request_id());
          return;
        }
        last_reset_ = {c.request_id(), c.seed()};
        spdlog::debug("sim control: reset with seed {}", c.seed());
        reset_seed_ = c.seed();  // this episode ends; the next one starts from this seed
        end = true;
      }
    });
    return end;
  }

  // Compares the agents' shared estimates for the current tick with the truth (after the
  // first seconds of an episode, when the filters have converged): the localisation error
  // of the whole system, as the team sees it.
  void score_estimates() {
    if (!pose_in_) return;
    pose_in_->take([&](const msg::PoseEstimate& p) {
      if (p.tick() != tick_ || stepper_.world().episode_time_s() < kSettle_s) return;
      const int i = scenario_.robot_index(p.robot_id());
      if (i < 0) return;
      const Pose2 truth = stepper_.world().robot_pose(static_cast<std::size_t>(i));
      pose_error_m_ += std::hypot(p.pose().x() - truth.x, p.pose().y() - truth.y);
      heading_error_rad_ += std::abs(wrap_angle(p.pose().theta() - truth.theta));
      ++pose_samples_;
    });
  }

 public:
  static constexpr double kSettle_s = 3.0;
  double pose_error_cm_mean() const {
    return pose_samples_ ? 100.0 * pose_error_m_ / pose_samples_ : -1;
  }
  double heading_error_deg_mean() const {
    return pose_samples_ ? heading_error_rad_ / pose_samples_ * 180.0 / kPi : -1;
  }
  std::uint64_t pose_samples() const { return pose_samples_; }

 private:
  void publish_truth(const EpisodeResult& r) {
    msg::SimTruth t;
    t.tick(tick_);
    t.stamp(static_cast<double>(tick_) * scenario_.control_period_s);
    t.episode(r.episode);
    const Vec2 b = stepper_.world().ball_position(), v = stepper_.world().ball_velocity();
    t.ball().x(b.x);
    t.ball().y(b.y);
    t.ball_vx(v.x);
    t.ball_vy(v.y);
    for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
      msg::RobotTruth rt;
      rt.robot_id(scenario_.robots[i].id);
      rt.team(static_cast<std::uint8_t>(scenario_.robots[i].team));
      const Pose2 p = stepper_.world().robot_pose(i);
      rt.pose().x(p.x);
      rt.pose().y(p.y);
      rt.pose().theta(p.theta);
      rt.holding_ball(stepper_.world().ball_holder() == static_cast<int>(i));
      t.robots().push_back(rt);
    }
    truth_out_.write(t);
  }

  void publish_game(const EpisodeResult& r, std::uint8_t phase, const std::string& event) {
    msg::GameState g;
    g.episode(r.episode);
    g.seed(r.seed);
    g.phase(phase);
    const bool blue_attacks = scenario_.attacking_team == Team::kBlue;
    g.score_blue(blue_attacks ? score_for_ : score_against_);
    g.score_yellow(blue_attacks ? score_against_ : score_for_);
    g.episode_time(stepper_.world().episode_time_s());
    g.collisions(static_cast<std::uint32_t>(stepper_.world().collisions()));
    g.last_event(event);
    g.lockstep(scenario_.clock == sim::ClockMode::kLockstep);
    for (const auto& robot : scenario_.robots) {
      msg::Player player;
      player.robot_id(robot.id);
      player.team(static_cast<std::uint8_t>(robot.team));
      g.players().push_back(player);
    }
    game_out_.write(g);
  }

  bool all_answered() const {
    return std::all_of(answered_.begin(), answered_.end(), [](bool a) { return a; });
  }
  std::string missing() const {
    std::string out;
    for (std::size_t i = 0; i < answered_.size(); ++i) {
      if (!answered_[i]) out += (out.empty() ? "" : ", ") + scenario_.robots[i].id;
    }
    return out;
  }

  contract::Participant& participant_;
  const sim::Scenario& scenario_;
  sim::Stepper stepper_;
  std::vector<contract::Writer<msg::RobotSensing>> sensing_out_;
  std::vector<std::unique_ptr<contract::Reader<msg::MotionCommand>>> cmd_in_;
  contract::Writer<msg::SimTruth> truth_out_;
  contract::Writer<msg::GameState> game_out_;
  std::unique_ptr<contract::Reader<msg::SimControl>> control_in_;
  std::unique_ptr<contract::Reader<msg::PoseEstimate>> pose_in_;
  std::unique_ptr<contract::Reader<msg::AgentStatus>> status_in_;
  static constexpr std::uint32_t kWarmUpEpisode = msg::WARM_UP_EPISODE;
  // Lockstep: the first episode's first tick (the warm-up ticks are below it).
  static constexpr std::uint64_t kFirstEpisodeTick = 100000;
  double pose_error_m_ = 0, heading_error_rad_ = 0;
  std::uint64_t pose_samples_ = 0;
  contract::DataWaiter waiter_;
  std::vector<msg::RobotSensing> sensing_ = std::vector<msg::RobotSensing>(16);
  std::vector<sim::Command> last_cmd_;
  std::vector<Clock::time_point> last_cmd_time_;
  std::vector<bool> answered_;
  std::uint64_t tick_ = 0;
  std::uint64_t invalid_answers_ = 0;  // out-of-range commands that answered a lockstep tick
  std::uint32_t score_for_ = 0, score_against_ = 0;
  bool stop_ = false;
  bool controlled_ = false;
  std::optional<std::uint64_t> reset_seed_;
  std::optional<std::pair<std::uint32_t, std::uint64_t>> last_reset_;  // request id, seed
  double wall_s_ = 0, sim_s_ = 0;
};

void write_report(const std::string& path, const sim::Scenario& scenario,
                  const std::vector<EpisodeResult>& results, const SimBridge& bridge) {
  std::ofstream out(path + ".tmp");
  int goals = 0;
  for (const auto& r : results) goals += r.outcome == sim::EpisodeOutcome::kGoalFor;
  out << "{\"scenario\": \"" << scenario.name << "\", \"episodes\": " << results.size()
      << ", \"goals\": " << goals << ", \"sim_seconds\": " << bridge.sim_seconds()
      << ", \"wall_seconds\": " << bridge.wall_seconds()
      << ", \"realtime_factor\": " << bridge.realtime_factor()
      << ", \"rejected_samples\": " << bridge.rejected()
      << ", \"pose_error_cm_mean\": " << bridge.pose_error_cm_mean()
      << ", \"heading_error_deg_mean\": " << bridge.heading_error_deg_mean()
      << ", \"pose_samples\": " << bridge.pose_samples() << ", \"results\": [";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    out << (i ? ", " : "") << "{\"episode\": " << r.episode << ", \"seed\": " << r.seed
        << ", \"outcome\": \"" << (r.reset ? "reset" : outcome_name(r.outcome))
        << "\", \"time_s\": " << r.time_s << ", \"collisions\": " << r.collisions << "}";
  }
  out << "]}\n";
  out.close();
  std::rename((path + ".tmp").c_str(), path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  tacit::contract::install_shutdown_handler();
  CLI::App app{"tacit-sim: Box2D field, robots, ball and referee on the robots' DDS topics"};
  std::string scenario_path, log_level = "info", report, clock;
  int episodes = -1;
  long long seed = -1;
  bool print_robots = false, print_secure = false;
  app.add_option("--scenario", scenario_path, "scenario YAML (deploy/scenarios/*.yaml)")
      ->required();
  app.add_option("--episodes", episodes, "override the scenario's episode count")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "override the scenario's seed")->check(CLI::NonNegativeNumber);
  app.add_option("--clock", clock, "override the clock: lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--report", report, "write a JSON summary of the run here");
  bool controlled = false, score_localisation = false;
  app.add_flag("--score-localisation", score_localisation,
               "compare the agents' shared pose estimates with the truth (report and summary)");
  app.add_flag("--controlled", controlled,
               "start every episode on a reset request on sim/control (deploy/tacit eval)");
  app.add_flag("--print-robots", print_robots,
               "print 'id team config' for each robot and exit (used by deploy/tacit launch)");
  app.add_flag("--print-secure", print_secure,
               "print 'true' if the scenario turns DDS Security on, else 'false', and exit");
  tacit::contract::cli::add_log_level(app, log_level);
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-sim")) return *status;
  start_logging(log_level, "sim");

  return run_reporting_errors("tacit-sim", [&] {
    tacit::sim::Scenario scenario = tacit::sim::Scenario::load(scenario_path);
    if (print_robots) {
      for (const auto& r : scenario.robots) {
        fmt::print("{} {} {}\n", r.id, tacit::team_name(r.team), r.config);
      }
      return 0;
    }
    if (print_secure) {
      fmt::print("{}\n", scenario.secure ? "true" : "false");
      return 0;
    }
    if (!clock.empty()) {
      scenario.clock =
          clock == "lockstep" ? tacit::sim::ClockMode::kLockstep : tacit::sim::ClockMode::kRealTime;
    }
    const int n = episodes > 0 ? episodes : scenario.episodes;
    const std::uint64_t s = seed >= 0 ? static_cast<std::uint64_t>(seed) : scenario.seed;
    tacit::contract::Participant participant({.name = "tacit_sim"});
    SimBridge bridge(scenario, participant, score_localisation);
    bridge.set_controlled(controlled);
    spdlog::info("scenario {} ({} robots, {} clock), {} episode(s), seed {}, domain {}",
                 scenario.name, scenario.robots.size(),
                 scenario.clock == tacit::sim::ClockMode::kLockstep ? "lockstep" : "real-time", n,
                 s, participant.domain_id());
    const auto results = bridge.run(n, s);
    int goals = 0;
    for (const auto& r : results) goals += r.outcome == tacit::sim::EpisodeOutcome::kGoalFor;
    // The localisation errors only when measured (--score-localisation): a -1.0 read as a figure.
    std::string localisation;
    if (bridge.pose_samples() > 0) {
      localisation = fmt::format(" pose_error_cm={:.1f} heading_error_deg={:.1f}",
                                 bridge.pose_error_cm_mean(), bridge.heading_error_deg_mean());
    }
    fmt::print("episodes={} goals={} sim_s={:.1f} wall_s={:.2f} realtime_factor={:.1f}{}\n",
               results.size(), goals, bridge.sim_seconds(), bridge.wall_seconds(),
               bridge.realtime_factor(), localisation);
    if (!report.empty()) write_report(report, scenario, results, bridge);
    // Let reliable, transient-local 'finished' reach every agent before we go (on a lossy
    // link that may take a few resends).
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!tacit::contract::shutdown_requested())
      bridge.flush_game_state(std::chrono::milliseconds(1500));
    if (tacit::contract::shutdown_requested()) return 130;
    // A shutdown requested on sim/control (a trainer that is done) is a clean end too.
    const bool complete =
        bridge.stopped_on_request() ||
        (static_cast<int>(results.size()) == n &&
         (results.empty() || results.back().outcome != tacit::sim::EpisodeOutcome::kRunning ||
          results.back().reset));
    return complete ? 0 : 1;
  });
}
