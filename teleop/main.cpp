// tacit-teleop: the trainer's participant (sec. III-D). Drives one robot in training mode
// from a joystick, the keyboard or the scripted demonstrator, and records every training
// sample the robot sends back into an append-only training log.

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <thread>

#include "tacit/config.hpp"
#include "tacit/contract/cli.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/contract/shell.hpp"
#include "tacit/teleop/belief_by_tick.hpp"
#include "tacit/teleop/demonstrator.hpp"
#include "tacit/teleop/joystick_source.hpp"
#include "tacit/teleop/keyboard_source.hpp"
#include "tacit/teleop/raw_terminal.hpp"
#include "tacit/training/training_log.hpp"

namespace {

using namespace tacit;
namespace msg = tacit::msg;
namespace topics = tacit::contract::topics;
using Clock = std::chrono::steady_clock;
// How long a human trainer's last command (stop, leave training mode) may take to be
// acknowledged by the robot before the process exits anyway.
constexpr auto kFlushLastCommand = std::chrono::milliseconds(1000);

// What each behaviour's inputs are bound to while it is trained (Table I objects).
std::map<std::string, std::string> default_bindings(teleop::Behavior b) {
  switch (b) {
    case teleop::Behavior::kGetObject:
      return {{"object", "ball"}};
    case teleop::Behavior::kAvoidObject:
      return {{"object", "nearest_opponent"}};
    case teleop::Behavior::kGoSideline:
      return {};
    case teleop::Behavior::kMoveInParallel:
      return {{"object", "nearest_teammate"}};
    case teleop::Behavior::kDefendObject:
      return {{"object1", "own_goal"}, {"object2", "nearest_opponent"}};
  }
  return {};
}

training::ObjectState object(const msg::ObjectBelief& b) { return {b.valid(), b.x(), b.y()}; }

training::TrainingRecord to_record(const msg::TrainingSample& s) {
  training::TrainingRecord r;
  r.seq = s.sequence_number();
  r.stamp_s = s.stamp();
  r.episode = s.episode();
  r.robot = {s.pose().x(), s.pose().y(), s.pose().theta()};
  r.position_sigma_m = s.position_sigma();
  r.holding_ball = s.holding_ball();
  r.ball = object(s.ball());
  r.ball_age_s = s.ball_age();
  r.nearest_teammate = object(s.nearest_teammate());
  r.nearest_opponent = object(s.nearest_opponent());
  r.own_goal = object(s.own_goal());
  r.enemy_goal = object(s.enemy_goal());
  r.sideline_ref_rad = s.sideline_ref();
  r.forward = s.forward();
  r.strafe = s.strafe();
  r.turn = s.turn();
  r.action = s.action();
  return r;
}

// Appends every training sample of our robot to the log; counts sequence gaps.
class Recorder {
 public:
  Recorder(const std::string& path, const training::TrainingLogHeader& header)
      : log_(path, header) {}
  void on_sample(const msg::TrainingSample& s) {
    if (expected_ != 0 && s.sequence_number() > expected_) {
      gaps_ += s.sequence_number() - expected_;
      spdlog::warn("recorder: {} training sample(s) missing before #{}",
                   s.sequence_number() - expected_, s.sequence_number());
    }
    if (s.sequence_number() < expected_) ++restarts_;  // the agent restarted its count
    expected_ = s.sequence_number() + 1;
    log_.append(to_record(s));
  }
  // A sample heard but not training (see `record` below): not a gap, not written.
  void skip(const msg::TrainingSample& s) {
    expected_ = std::max(expected_, s.sequence_number() + 1);
  }
  std::uint64_t written() const { return log_.written(); }
  std::uint64_t gaps() const { return gaps_; }
  std::uint64_t failed() const { return log_.failed(); }
  void sync() { log_.sync(); }

 private:
  training::TrainingLogWriter log_;
  std::uint64_t expected_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t restarts_ = 0;
};

teleop::TruthSnapshot snapshot(const msg::SimTruth& t, const std::string& robot, Team& team,
                               bool& found) {
  teleop::TruthSnapshot s;
  s.stamp_s = t.stamp();
  s.ball = {t.ball().x(), t.ball().y()};
  found = false;
  for (const auto& r : t.robots()) {
    if (r.robot_id().to_string() == robot) {
      team = static_cast<Team>(r.team());
      found = true;
    }
  }
  s.team = team;
  for (const auto& r : t.robots()) {
    const Pose2 p{r.pose().x(), r.pose().y(), r.pose().theta()};
    if (r.robot_id().to_string() == robot) {
      s.trainee = p;
      s.trainee_holds_ball = r.holding_ball();
    } else if (static_cast<Team>(r.team()) == team) {
      s.teammates.push_back(p);
    } else {
      s.opponents.push_back(p);
      s.opponent_holds_ball.push_back(r.holding_ball());
    }
  }
  return s;
}

// The trainer's command for the robot: tick 0 for a person in real time (the robot uses the
// newest), the sim tick for the scripted trainer in lockstep.
msg::TeleopCommand teleop_command(const std::string& robot, const std::string& behavior,
                                  std::uint32_t seq, std::uint64_t tick, double stamp,
                                  bool training, double forward, double strafe, double turn,
                                  int action) {
  msg::TeleopCommand cmd;
  cmd.robot_id(robot);
  cmd.sequence_number(seq);
  cmd.tick(tick);
  cmd.stamp(stamp);
  cmd.training(training);
  cmd.behavior(behavior);
  cmd.forward(static_cast<float>(forward));
  cmd.strafe(static_cast<float>(strafe));
  cmd.turn(static_cast<float>(turn));
  cmd.action(static_cast<std::uint8_t>(action));
  return cmd;
}

struct Options {
  std::string robot, behavior, source = "demonstrator", log_path;
  std::string device = "/dev/input/js0", joystick_config;
  double duration_s = 420;       // sim seconds of teleoperation (the paper: 5-10 minutes)
  double wait_for_sim_s = 60;    // demonstrator: wall seconds for the sim's first episode
  double wait_for_robot_s = 30;  // joystick, keyboard: wall seconds for the robot to listen
  std::uint64_t seed = 1;
  bool play = false;  // demonstrator: drive in someone else's episodes, never reset or stop the sim
  // demonstrator: what it acts on: the sim's truth, or the robot's own belief (its pose
  // estimate, the opponent it knows of) in place of all of it, of its pose or of the opponent
  std::string sees = "truth";
};

training::TrainingLogHeader log_header(const Options& o, teleop::Behavior behavior,
                                       const std::string& source) {
  training::TrainingLogHeader header;
  header.robot = o.robot;
  header.behavior = o.behavior;
  header.bindings = default_bindings(behavior);
  header.source = source;
  if (auto dir = std::filesystem::path(o.log_path).parent_path(); !dir.empty()) {
    std::filesystem::create_directories(dir);
  }
  return header;
}

// The one line a trainer whose robot's agent never listened exits with (after its report).
int robot_unheard_exit(const std::string& robot, double waited_s, std::string_view since) {
  std::fflush(stdout);
  fmt::print(stderr,
             "tacit-teleop: no reader of {} (robot {}'s agent) matched within {:g} s{}; is the "
             "agent running on this DDS domain?\n",
             contract::topic_name(topics::kTeleop, robot), robot, waited_s, since);
  return 1;
}

// A person with a joystick or the keyboard, against the real-time sim (or a robot).
int run_human(const Options& o, teleop::Behavior behavior) {
  std::unique_ptr<teleop::InputSource> source;
  if (o.source == "joystick") {
    teleop::JoystickParams params;
    if (!o.joystick_config.empty()) {
      params = teleop::JoystickParams::from_config(ConfigNode::load_file(o.joystick_config));
    }
    source = std::make_unique<teleop::JoystickSource>(o.device, params);
  } else {
    source = std::make_unique<teleop::KeyboardSource>(STDIN_FILENO);
  }
  Recorder recorder(o.log_path, log_header(o, behavior, o.source));
  contract::Participant participant({.name = "tacit_teleop_" + o.robot});
  auto samples = participant.reader(topics::kTrainingSample, o.robot);
  auto teleop_out = participant.writer(topics::kTeleop, o.robot);
  spdlog::info("{}: training {} on {}; {}", o.source, o.behavior, o.robot,
               o.source == "keyboard"
                   ? "w/s forward, a/d strafe, q/e turn, space stop, k kick, p pass, t training "
                     "on/off, x quit"
                   : "stick to drive, buttons kick/pass");
  bool training = true;
  std::uint32_t seq = 0;
  const auto period = std::chrono::milliseconds(100);
  const auto started = Clock::now();
  auto next = started + period;
  int status = 0;
  // Commands only reach the robot while its agent's reader is matched, so the person is told,
  // one line each, when it has not listened after a moment, when it does, and when it stops
  // (the agent died or left); one that never listens within --wait-for-robot-s is an exit 1.
  constexpr auto kSayWaitingAfter = std::chrono::seconds(1);
  const char* const quit_key = o.source == "keyboard" ? "x" : "Ctrl-C";
  const std::string teleop_topic = contract::topic_name(topics::kTeleop, o.robot);
  bool listening = false, ever_listened = false, said_waiting = false, robot_unheard = false;
  const auto watch_robot = [&] {
    const bool heard = teleop_out.matched() > 0;
    if (heard && !listening) {
      if (said_waiting) spdlog::info("{}: robot {}'s agent is listening", o.source, o.robot);
      said_waiting = false;
      ever_listened = true;
    } else if (!heard && listening) {
      spdlog::warn("{}: robot {}'s agent stopped listening on {}; waiting for it ({} quits)",
                   o.source, o.robot, teleop_topic, quit_key);
      said_waiting = true;
    } else if (!heard && !ever_listened) {
      const auto waited = Clock::now() - started;
      if (!said_waiting && waited >= kSayWaitingAfter) {
        spdlog::warn("{}: waiting for robot {}'s agent to listen on {} (at most {:g} s; {} quits)",
                     o.source, o.robot, teleop_topic, o.wait_for_robot_s, quit_key);
        said_waiting = true;
      }
      robot_unheard = waited >= std::chrono::duration<double>(o.wait_for_robot_s);
    }
    listening = heard;
  };
  auto publish = [&](const teleop::OperatorCommand& c, bool train) {
    const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    teleop_out.write(teleop_command(o.robot, o.behavior, ++seq, 0, now, train, c.forward, c.strafe,
                                    c.turn, static_cast<int>(c.action)));
  };
  while (!contract::shutdown_requested()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now());
    const teleop::PollResult r = source->poll(std::max(left, std::chrono::milliseconds(0)));
    samples->take([&](const msg::TrainingSample& smp) { recorder.on_sample(smp); });
    if (!r.ok()) {
      publish({}, training);  // stop the robot
      spdlog::error("{}: {} ({}); stopping the robot", o.source, teleop::to_string(r.error),
                    std::strerror(r.error_number));
      status = 1;
      break;
    }
    if (r.command.quit) break;
    if (r.command.toggle_training) {
      training = !training;
      spdlog::info("training mode {}", training ? "on" : "off");
    }
    if (Clock::now() >= next) {
      watch_robot();
      if (robot_unheard) break;
      publish(r.command, training);
      next += period;
    }
  }
  publish({}, false);  // leave training mode, standing still
  // ...and see it delivered: deleting the writer at exit drops a sample not yet acknowledged,
  // and the robot would then walk on its last command until that went stale.
  if (listening && !teleop_out.flush(kFlushLastCommand)) {
    spdlog::warn("{}: robot {}'s agent did not acknowledge the last (stop) command", o.source,
                 o.robot);
  }
  samples->take([&](const msg::TrainingSample& smp) { recorder.on_sample(smp); });
  recorder.sync();
  const std::uint64_t rejected_input = source->rejected();
  source.reset();  // restores the terminal before the report
  fmt::print("recorded={} gaps={} write_failures={} rejected_input={} log={}\n", recorder.written(),
             recorder.gaps(), recorder.failed(), rejected_input, o.log_path);
  if (robot_unheard) return robot_unheard_exit(o.robot, o.wait_for_robot_s, "");
  return status != 0 ? status : (recorder.failed() == 0 ? 0 : 1);
}

int run_demonstrator(const Options& o, teleop::Behavior behavior) {
  Recorder recorder(o.log_path,
                    log_header(o, behavior, "demonstrator seed=" + std::to_string(o.seed)));

  contract::Participant participant({.name = "tacit_teleop_" + o.robot});
  auto truth = participant.reader(topics::kSimTruth);
  auto game = participant.reader(topics::kGameState);
  auto samples = participant.reader(topics::kTrainingSample, o.robot);
  auto teleop_out = participant.writer(topics::kTeleop, o.robot);
  auto control_out = participant.writer(topics::kSimControl);
  contract::DataWaiter waiter;
  waiter.attach(*truth);
  waiter.attach(*game);
  waiter.attach(*samples);
  // The trainer also hears the robot's sensing, on the truth as on the belief: see `waiting`
  // below.
  const bool on_belief = o.sees != "truth";
  auto sensing = participant.reader(topics::kSensing, o.robot);
  waiter.attach(*sensing);

  teleop::DemonstratorParams params;
  params.seed = o.seed;
  params.choose_starts = !o.play;  // in someone else's episodes, every start is theirs
  teleop::Demonstrator demo(behavior, FieldModel::standard(), params);
  std::mt19937_64 reset_rng(o.seed * 7919 + 17);
  spdlog::info("demonstrator training {} on {} for {:.0f} s of sim time, log {}", o.behavior,
               o.robot, o.duration_s, o.log_path);

  Team team = Team::kBlue;
  std::uint32_t episode = UINT32_MAX;
  std::uint32_t seq = 0;
  double trained_s = 0, last_stamp = -1;
  bool reset_asked = false, shutdown_sent = false, finished = false;
  // The episode and tick the last control request came on. The sim has the request before
  // it can run that tick, so it never runs it: whether the robot's sample of it exists
  // depends on timing alone, and it is not recorded (nor any later one of that episode).
  std::optional<std::pair<std::uint32_t, std::uint64_t>> cut_at;
  // The robot's beliefs (own pose, nearest opponent) by tick, for a trainer that acts on them.
  teleop::BeliefByTick<msg::TrainingSample> beliefs;
  const auto record = [&](const msg::TrainingSample& s) {
    beliefs.add(s.episode(), s.tick(), s);
    if (!cut_at || s.episode() != cut_at->first || s.tick() < cut_at->second) {
      recorder.on_sample(s);
    } else {
      recorder.skip(s);
    }
  };
  Clock::time_point shutdown_at{};
  std::uint32_t request = 0;
  // A truth waiting for the sim's sensing of its tick (and, for a trainer on the belief, for
  // the robot's belief of the tick before): the sim publishes the truth after each step, also the
  // last one of an episode that ends (a goal, a timeout), and then goes on to the next episode
  // without waiting for us; whether we had answered that last truth before the next
  // episode's replaced it was a race, and answering it draws the demonstrator's noise. The
  // sim asks the robot (sensing) for every tick it will run, and for no other, so a truth is
  // answered only once its tick's sensing has come; the last truth of an ended episode never
  // is. In lockstep the sim runs no further tick until we answer, so no truth is lost. (A
  // trainer on the truth once answered without waiting: which of its runs' first truths it
  // answered, and so its noise, changed run to run, and move in parallel's case-base with it.)
  std::optional<msg::SimTruth> waiting;
  std::optional<std::pair<std::uint32_t, std::uint64_t>> sensed;  // newest sensing heard
  Clock::time_point waiting_since{};
  constexpr auto kMaxWaitForBelief = std::chrono::seconds(10);
  constexpr auto kMaxWaitForRobot = std::chrono::seconds(5);
  bool robot_unheard = false;  // no reader of the robot's teleop topic within kMaxWaitForRobot
  // No episode's truth within --wait-for-sim-s: no sim on this domain, or one that never left
  // its warm-up (it waits there for the scenario's agents).
  const auto started_at = Clock::now();
  bool sim_heard = false, episode_heard = false, sim_unheard = false;
  const auto answer = [&](const msg::SimTruth& t) {
    bool found = false;
    teleop::TruthSnapshot snap = snapshot(t, o.robot, team, found);
    if (!found) return;
    if (o.sees != "truth") {
      // What the robot believes instead of the truth (nothing before its first sample of
      // the episode): its pose estimate, the opponent its world model holds, or both; of
      // the tick before this truth's, always (see BeliefByTick).
      const bool pose = o.sees != "belief_opponent", opponent = o.sees != "belief_pose";
      const msg::TrainingSample* belief = beliefs.for_truth(t.episode(), t.tick());
      const bool fresh = belief != nullptr;
      if (pose && fresh) {
        snap.trainee = {belief->pose().x(), belief->pose().y(), belief->pose().theta()};
      }
      if (opponent) {
        snap.opponents.clear();
        snap.opponent_holds_ball.clear();
        if (fresh && belief->nearest_opponent().valid()) {
          snap.opponents.push_back(
              {belief->nearest_opponent().x(), belief->nearest_opponent().y(), 0.0});
          snap.opponent_holds_ball.push_back(false);
        }
      }
    }
    if (t.episode() != episode) {
      episode = t.episode();
      demo.start_run(t.stamp());
      reset_asked = false;
      last_stamp = -1;
    }
    if (last_stamp >= 0) trained_s += t.stamp() - last_stamp;
    last_stamp = t.stamp();
    const teleop::DemoCommand c = demo.command(snap);
    // Control requests go out before this tick's command, and the command only once the
    // sim has acknowledged them: the robot answers the tick only with the command, so the
    // sim has the request before it can run the tick (the two paths, direct and through
    // the agent, do not keep order by themselves), and a seeded training run ends its runs
    // (and itself) on the same ticks every time.
    const auto delivered = [&] {
      if (!control_out.flush(std::chrono::milliseconds(2000))) {
        spdlog::warn("demonstrator: the sim has not acknowledged control request {} after 2 s",
                     request);
      }
    };
    if (demo.run_finished() && !reset_asked && !o.play) {
      msg::SimControl reset;
      reset.request_id(++request);
      reset.command(msg::SIM_RESET);
      reset.seed(reset_rng());
      control_out.write(reset);
      delivered();
      cut_at = std::make_pair(t.episode(), t.tick());
      reset_asked = true;
    }
    if (trained_s >= o.duration_s && !o.play) {
      msg::SimControl stop;
      stop.request_id(++request);
      stop.command(msg::SIM_SHUTDOWN);
      control_out.write(stop);
      delivered();
      shutdown_sent = true;
      shutdown_at = Clock::now();
      cut_at = std::make_pair(t.episode(), t.tick());
      spdlog::info("demonstrator: {:.0f} s trained, stopping the sim", trained_s);
    }
    // The first command only once the robot's reader is matched: a command written before
    // (volatile) is lost, the robot then waits 10 s and goes on without it, and the run is not
    // the same as one where it came. No reader by then: nothing drives that robot.
    if (seq == 0 && !teleop_out.wait_for_reader(kMaxWaitForRobot)) {
      robot_unheard = !contract::shutdown_requested();  // Ctrl-C ended the wait: no error
      return;
    }
    teleop_out.write(teleop_command(o.robot, o.behavior, ++seq, t.tick(), t.stamp(), true,
                                    c.forward, c.strafe, c.turn, c.action));
  };
  while (!contract::shutdown_requested() && !finished && !robot_unheard && !sim_unheard) {
    waiter.wait(std::chrono::milliseconds(100));
    samples->take(record);
    game->take([&](const msg::GameState& g) {
      if (g.phase() == msg::PHASE_FINISHED) finished = true;
    });
    truth->take([&](const msg::SimTruth& t) {
      sim_heard = true;
      if (t.episode() == msg::WARM_UP_EPISODE || shutdown_sent) return;
      episode_heard = true;
      if (waiting && waiting->episode() == t.episode()) {
        spdlog::warn("demonstrator: truth of tick {} replaced unanswered", waiting->tick());
      }
      waiting = t;
      waiting_since = Clock::now();
    });
    sensing->take([&](const msg::RobotSensing& s) {
      const std::pair<std::uint32_t, std::uint64_t> at{s.episode(), s.tick()};
      if (!sensed || at.first != sensed->first || at.second > sensed->second) sensed = at;
    });
    if (waiting && !shutdown_sent) {
      const bool asked =
          sensed && sensed->first == waiting->episode() && sensed->second >= waiting->tick();
      const bool ready =
          asked && (!on_belief || beliefs.ready(waiting->episode(), waiting->tick(), seq > 0));
      if (!ready && Clock::now() - waiting_since > kMaxWaitForBelief) {
        spdlog::warn("demonstrator: no {} of tick {} after {} s: acting without it",
                     asked ? "belief" : "sensing", asked ? waiting->tick() - 1 : waiting->tick(),
                     kMaxWaitForBelief.count());
      }
      if (ready || Clock::now() - waiting_since > kMaxWaitForBelief) {
        const msg::SimTruth t = *waiting;
        waiting.reset();
        answer(t);
      }
    }
    if (shutdown_sent && Clock::now() - shutdown_at > std::chrono::seconds(5)) break;
    if (!episode_heard &&
        Clock::now() - started_at > std::chrono::duration<double>(o.wait_for_sim_s)) {
      sim_unheard = true;
    }
  }
  samples->take(record);
  recorder.sync();
  fmt::print("recorded={} gaps={} write_failures={} trained_s={:.1f} log={}\n", recorder.written(),
             recorder.gaps(), recorder.failed(), trained_s, o.log_path);
  if (demo.runs() > 0 || demo.rejected_starts() > 0) {
    fmt::print("runs={} starts_turned_down={}\n", demo.runs(), demo.rejected_starts());
  }
  if (sim_unheard) {
    std::fflush(stdout);
    fmt::print(
        stderr,
        "tacit-teleop: no episode on {} within {:g} s ({}); is tacit-sim running, with "
        "robot {}'s agent, on this DDS domain?\n",
        contract::topic_name(topics::kSimTruth, o.robot), o.wait_for_sim_s,
        sim_heard ? "only the sim's warm-up: it waits for its agents" : "nothing heard on it",
        o.robot);
    return 1;
  }
  if (robot_unheard) {
    return robot_unheard_exit(o.robot, static_cast<double>(kMaxWaitForRobot.count()),
                              " of the sim's first tick");
  }
  return recorder.failed() == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  tacit::contract::install_shutdown_handler();
  // A second Ctrl-C (or SIGTERM/SIGHUP) ends the process at once: put the keyboard
  // trainer's terminal back first.
  tacit::contract::set_last_resort_hook(tacit::teleop::restore_raw_terminals);
  CLI::App app{"tacit-teleop: train a robot by joystick, keyboard or scripted demonstrator"};
  Options o;
  std::string log_level = "info";
  app.add_option("--robot", o.robot, "the robot to train, e.g. r1")->required();
  app.add_option("--behavior", o.behavior,
                 "get_object, avoid_object, go_sideline, move_in_parallel or defend_object")
      ->required();
  app.add_option("--source", o.source,
                 "demonstrator (scripted trainer), joystick or keyboard (w/s forward/back, a/d "
                 "strafe left/right, q/e turn left/right, space stop, k kick, p pass, t "
                 "training on/off, x quit)")
      ->check(CLI::IsMember({"demonstrator", "joystick", "keyboard"}))
      ->capture_default_str();
  app.add_option("--log", o.log_path, "training log to append to (default logs/<behavior>.csv)");
  app.add_option("--duration-s", o.duration_s, "demonstrator: sim seconds of training")
      ->check(CLI::Range(1.0, 36000.0))
      ->capture_default_str();
  app.add_option("--seed", o.seed, "demonstrator: seed of its noise and of the run starts")
      ->capture_default_str();
  app.add_option("--wait-for-sim-s", o.wait_for_sim_s,
                 "demonstrator: give up (exit 1) if no episode has started after this many "
                 "seconds")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--wait-for-robot-s", o.wait_for_robot_s,
                 "joystick, keyboard: give up (exit 1) if the robot's agent has not listened "
                 "after this many seconds")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_flag("--play", o.play,
               "demonstrator: play in the episodes another tool runs (e.g. tacit-eval, to measure "
               "the trainer itself), never resetting or stopping the sim; ends when the sim has "
               "finished");
  app.add_option("--sees", o.sees,
                 "demonstrator: acts on the sim's truth, or on the robot's own belief (from its "
                 "training samples: pose estimate and the opponent it knows of) for all of it, "
                 "for its pose only or for the opponent only")
      ->check(CLI::IsMember({"truth", "belief", "belief_pose", "belief_opponent"}))
      ->capture_default_str();
  app.add_option("--device", o.device, "joystick: the device (or a FIFO of js_event records)")
      ->capture_default_str();
  app.add_option("--joystick-config", o.joystick_config, "joystick: axis map YAML");
  tacit::contract::cli::add_log_level(app, log_level);
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-teleop")) return *status;
  tacit::contract::shell::start_logging(log_level, "teleop " + o.robot);

  if (!tacit::contract::valid_robot_id(o.robot)) {
    fmt::print(stderr, "tacit-teleop: --robot '{}': must match [a-z0-9_]{{1,16}}\n", o.robot);
    return tacit::kExitBadInput;
  }
  const auto behavior = tacit::cbr::parse_behavior(o.behavior);
  if (!behavior) {
    fmt::print(stderr, "tacit-teleop: --behavior '{}': unknown behaviour\n", o.behavior);
    return tacit::kExitBadInput;
  }
  if (o.log_path.empty()) o.log_path = "logs/" + o.behavior + ".csv";
  try {
    if (o.source == "demonstrator") return run_demonstrator(o, *behavior);
    return run_human(o, *behavior);
  } catch (const tacit::ConfigError& e) {
    fmt::print(stderr, "tacit-teleop: {}\n", e.what());
    return tacit::kExitBadInput;
  } catch (const tacit::teleop::InputOpenError& e) {
    fmt::print(stderr, "tacit-teleop: {}\n", e.what());
    return tacit::kExitBadInput;
  } catch (const tacit::training::LogError& e) {
    fmt::print(stderr, "tacit-teleop: {}\n", e.what());
    return tacit::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "tacit-teleop: {}\n", e.what());
    return 1;
  }
}
