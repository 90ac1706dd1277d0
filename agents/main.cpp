// tacit-agent: one robot. Sensing in, pose and command out, every control period.
// A thin shell: all the thinking is in tacit_agent_core.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <deque>
#include <map>

#include "tacit/agent/agent_core.hpp"
#include "tacit/contract/cli.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/contract/shell.hpp"
#include "tacit/perception/detector.hpp"

namespace {

using namespace tacit;
namespace msg = tacit::msg;
namespace topics = tacit::contract::topics;

agent::Perception to_perception(const msg::RobotSensing& s) {
  agent::Perception p;
  p.stamp_s = s.stamp();
  p.odometry = Pose2{s.odom().dx(), s.odom().dy(), s.odom().dtheta()};
  p.holding_ball = s.holding_ball();
  p.landmarks.reserve(s.landmarks().size());
  for (const auto& l : s.landmarks()) {
    p.landmarks.push_back({l.landmark_id(), l.range(), l.bearing()});
  }
  for (const auto& o : s.objects()) {
    p.objects.push_back(
        {o.kind() == msg::OBJECT_BALL, static_cast<Team>(o.team()), o.bearing(), o.range()});
  }
  return p;
}

// A camera image in the sample: perception finds what it shows (in place of detections).
void perceive(const msg::RobotSensing& s, perception::Detector& detector,
              perception::Detections& scratch, agent::Perception& p) {
  const auto& im = s.image();
  if (im.width() == 0) return;
  const cv::Mat bgr(im.height(), im.width(), CV_8UC3, const_cast<std::uint8_t*>(im.data().data()));
  detector.detect(bgr, s.head_pan(), scratch);
  p.landmarks = scratch.landmarks;
  p.objects = scratch.objects;
}

// Teammates' poses by tick, so that in lockstep every agent uses the same (previous-tick)
// information whatever the delivery order: the run is deterministic for a seed.
// Only robots the referee names as teammates count (a pose from any other id changes
// nothing); with no referee yet, at most kMaxTeammates ids are kept, so a participant making
// up ids can neither fill the world model nor grow this without bound.
class TeamPoses {
 public:
  static constexpr std::size_t kMaxTeammates = 15;
  void add(const msg::PoseEstimate& p) {
    if (roster_known_ && std::find(roster_.begin(), roster_.end(), p.robot_id()) == roster_.end()) {
      return;
    }
    if (!history_.count(p.robot_id()) && history_.size() >= kMaxTeammates) return;
    auto& h = history_[p.robot_id()];
    // Kept in tick order, one pose a tick: a teammate publishes its last poses again in
    // lockstep (after a loss), so a tick may come twice or after a later one. Ticks far
    // behind the newest are a new sim bridge: its history starts over.
    if (!h.empty() && p.tick() + 5 < h.back().tick()) h.clear();
    auto at = std::find_if(h.begin(), h.end(), [&](const auto& q) { return q.tick() >= p.tick(); });
    if (at != h.end() && at->tick() == p.tick()) {
      *at = p;  // the newest word for that tick
      return;
    }
    h.insert(at, p);
    while (h.size() > 4) h.pop_front();
  }
  void forget(const std::string& id) { history_.erase(id); }
  // Returns the ids heard from that are not on the roster (now forgotten).
  std::vector<std::string> set_roster(std::vector<std::string> teammates) {
    roster_ = std::move(teammates);
    roster_known_ = true;
    std::vector<std::string> dropped;
    for (const auto& [id, h] : history_) {
      if (std::find(roster_.begin(), roster_.end(), id) == roster_.end()) dropped.push_back(id);
    }
    for (const auto& id : dropped) history_.erase(id);
    return dropped;
  }
  // True when every teammate on the roster that is alive (heard from in the last ticks, or
  // not yet heard from at the start of a run) has published for `tick`.
  bool have_tick(std::uint64_t tick, std::uint64_t first_tick) const {
    for (const auto& id : roster_) {
      const auto it = history_.find(id);
      if (it == history_.end() || it->second.empty()) {
        if (tick < first_tick + 3) return false;
        continue;
      }
      const std::uint64_t last = it->second.back().tick();
      if (last + 3 >= tick && last < tick) return false;
    }
    return true;
  }
  // Lockstep: every robot answers every tick, so each teammate on the roster has a pose for
  // `tick`. Returns the ids of those whose pose of `tick` has not come (empty: all there).
  std::string missing_at(std::uint64_t tick) const {
    std::string missing;
    for (const auto& id : roster_) {
      const auto it = history_.find(id);
      const bool there = it != history_.end() &&
                         std::any_of(it->second.begin(), it->second.end(),
                                     [&](const msg::PoseEstimate& p) { return p.tick() == tick; });
      if (!there) missing += (missing.empty() ? "" : ", ") + id;
    }
    return missing;
  }
  template <typename F>
  void for_each_at_or_before(std::uint64_t tick, F&& f) const {
    for (const auto& [id, h] : history_) {
      for (auto it = h.rbegin(); it != h.rend(); ++it) {
        if (it->tick() <= tick) {
          f(*it);
          break;
        }
      }
    }
  }

 private:
  std::map<std::string, std::deque<msg::PoseEstimate>> history_;
  std::vector<std::string> roster_;
  bool roster_known_ = false;
};

// Sensing samples waiting for their answer, oldest first. A camera image is 100 KB: samples
// are swapped in from the reader and recycled once answered, never copied.
class SensingQueue {
 public:
  // Takes what `s` holds; `s` gets a recycled sample's buffers in exchange.
  void push_swapping(msg::RobotSensing& s) {
    if (spare_.empty()) spare_.emplace_back();
    queue_.push_back(std::move(spare_.back()));
    spare_.pop_back();
    std::swap(queue_.back(), s);
  }
  const msg::RobotSensing& front() const { return queue_.front(); }
  void pop_front() {
    spare_.push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
  void clear() {
    while (!queue_.empty()) pop_front();
  }
  bool empty() const { return queue_.empty(); }
  std::size_t size() const { return queue_.size(); }

 private:
  std::deque<msg::RobotSensing> queue_;
  std::vector<msg::RobotSensing> spare_;
};

msg::ObjectBelief belief(std::optional<Vec2> p) {
  msg::ObjectBelief b;
  b.valid(p.has_value());
  if (p) {
    b.x(p->x);
    b.y(p->y);
  }
  return b;
}

// A decision's motion on the wire (a command, a status, a training sample): the one place it
// narrows to the messages' floats.
template <typename Msg>
void set_motion(Msg& m, const arbiter::Decision& d) {
  m.forward(static_cast<float>(d.forward));
  m.strafe(static_cast<float>(d.strafe));
  m.turn(static_cast<float>(d.turn));
  m.action(static_cast<std::uint8_t>(d.action));
}

// What the robot perceived this period and the trainer's command for it, for the training log.
msg::TrainingSample training_sample(const agent::AgentCore& core, const msg::RobotSensing& s,
                                    const arbiter::Decision& label, const std::string& behavior,
                                    std::uint64_t seq) {
  const auto& world = core.world();
  msg::TrainingSample t;
  t.robot_id(world.self_id());
  t.sequence_number(seq);
  t.tick(s.tick());
  t.stamp(s.stamp());
  t.episode(s.episode());
  t.behavior(behavior);
  t.pose().x(world.self_pose().x);
  t.pose().y(world.self_pose().y);
  t.pose().theta(world.self_pose().theta);
  t.position_sigma(world.self_sigma_m());
  t.holding_ball(world.holding_ball());
  t.ball(belief(world.ball() ? std::optional<Vec2>(world.ball()->position) : std::nullopt));
  t.ball_age(world.ball() ? static_cast<float>(world.ball_age_s()) : 0.0f);
  const auto* mate = world.nearest_teammate();
  t.nearest_teammate(belief(mate ? std::optional<Vec2>(mate->pose.position()) : std::nullopt));
  t.nearest_opponent(belief(world.nearest_opponent()));
  t.own_goal(belief(world.field().own_goal(world.team())));
  t.enemy_goal(belief(world.field().enemy_goal(world.team())));
  t.sideline_ref(world.field().enemy_goal(world.team()).x > 0 ? 0.0 : kPi);
  set_motion(t, label);
  return t;
}

// Viewers get a stride sample of the particle cloud every few ticks, and only while one is
// listening: an evaluation without a viewer pays nothing for it.
constexpr std::uint64_t kParticlesEveryTicks = 3;
constexpr std::size_t kParticlesSent = 300;

msg::ParticleCloud particle_sample(const localization::ParticleFilter& filter,
                                   const std::string& robot, const msg::RobotSensing& s) {
  msg::ParticleCloud cloud;
  cloud.robot_id(robot);
  cloud.tick(s.tick());
  cloud.stamp(s.stamp());
  const auto n = static_cast<std::size_t>(filter.xs().size());
  const std::size_t stride = std::max<std::size_t>(1, n / kParticlesSent);
  for (std::size_t i = 0; i < n && cloud.x().size() < kParticlesSent; i += stride) {
    cloud.x().push_back(filter.xs()[static_cast<Eigen::Index>(i)]);
    cloud.y().push_back(filter.ys()[static_cast<Eigen::Index>(i)]);
  }
  return cloud;
}

int run(const std::string& robot, Team team, const std::string& config_path,
        const std::string& colour_table) {
  // The camera's perception tells a goal's posts apart: the filter knows where they stand.
  const FieldModel field = perception::with_goal_posts(FieldModel::standard());
  const agent::AgentConfig config = agent::AgentConfig::load(config_path);
  perception::Detector detector(field, CameraModel::ers7(),
                                perception::ColourTable::load_file(colour_table));
  perception::Detections detections;
  agent::AgentCore core(robot, team, field, config);

  contract::Participant participant({.name = "tacit_agent_" + robot});
  auto sensing = participant.reader(topics::kSensing, robot);
  auto team_poses = participant.reader(topics::kTeamPose);
  // Teammates' statuses: a second sign of life beside their poses (see mate_heard_at). Only
  // in real time: in lockstep no teammate is ever dropped for silence, so the reader is
  // closed there (six samples a tick fewer for a team of three to deliver).
  auto statuses = participant.reader(topics::kAgentStatus);
  auto game = participant.reader(topics::kGameState);
  auto cmd_out = participant.writer(topics::kCommand, robot);
  auto pose_out = participant.writer(topics::kTeamPose, robot);
  auto status_out = participant.writer(topics::kAgentStatus, robot);
  auto particles_out = participant.writer(topics::kParticles, robot);
  auto teleop = participant.reader(topics::kTeleop, robot);
  auto training_out = participant.writer(topics::kTrainingSample, robot);
  contract::DataWaiter waiter;
  waiter.attach(*teleop);
  waiter.attach(*sensing);
  waiter.attach(*game);
  waiter.attach(*team_poses);
  spdlog::info("agent {} ({}) up: controller {}, domain {}, profile {}", robot, team_name(team),
               core.controller_name(), participant.domain_id(), participant.profile());

  TeamPoses mates;
  msg::MotionCommand last_cmd;
  bool answered_any = false;
  std::uint64_t last_tick = 0;
  std::uint32_t episode = UINT32_MAX;
  std::uint64_t episode_first_tick = 0;
  bool finished = false;
  SensingQueue pending;
  using Clock = std::chrono::steady_clock;
  Clock::time_point waiting_for_mates_since{};  // epoch: not waiting
  // Teammates' previous-tick poses. In lockstep the agent waits for exactly those (every robot
  // answers every tick, and a lost pose is published again, see kRepublishPosesAfter), so load
  // never changes what it knows; the bound only catches a teammate gone for good, loudly, as
  // the run then no longer replays. In real time the wait is short: the command must go out.
  constexpr auto kMateGoneLockstep = std::chrono::seconds(10);
  constexpr auto kMaxWaitForMatesRealTime = std::chrono::milliseconds(30);
  // Poses are best effort. In lockstep a robot that has answered and heard of no new tick for
  // this long publishes its last two poses again (a teammate may still wait for either).
  constexpr auto kRepublishPosesAfter = std::chrono::milliseconds(40);
  std::deque<msg::PoseEstimate> recent_poses;
  Clock::time_point republish_at{};
  // For tests: TACIT_TEST_DROP_POSE_EVERY=N leaves out the first publication of every N-th
  // tick's pose, as a lossy link would.
  const char* drop_env = std::getenv("TACIT_TEST_DROP_POSE_EVERY");
  const std::uint64_t drop_pose_every = drop_env ? std::strtoull(drop_env, nullptr, 10) : 0;
  // Bounded waits that ran out, by kind: named in the last line.
  int expired_roster = 0, expired_mates = 0, expired_trainer = 0;
  int poses_left_out = 0;
  bool lockstep = false;
  constexpr double kMaxTeammateClockLead_s = 1.0;
  // The referee's game state names the players; without one (a real robot with no game
  // controller) the agent goes on after this long.
  constexpr auto kMaxWaitForRoster = std::chrono::milliseconds(500);
  Clock::time_point first_sensing_at{};  // the waits below count from here
  bool roster_known = false;
  // Training mode (sec. III-D): the trainer's command is the motion command.
  std::optional<msg::TeleopCommand> trainer;
  Clock::time_point trainer_at{};
  constexpr auto kTrainerStale = std::chrono::milliseconds(500);  // a person, real time
  // A scripted trainer's command for the tick: a short wait, or a long one for a trainee that
  // expects its trainer (config expect_trainer), so load never changes a training run.
  const auto max_wait_for_trainer =
      config.expect_trainer ? std::chrono::milliseconds(10000) : std::chrono::milliseconds(200);
  Clock::time_point waiting_for_trainer_since{};
  std::uint64_t training_seq = 0;
  // Training samples are reliable but volatile: one written before the recorder's reader has
  // matched never reaches it. A trainer's recorder comes with its commands (tacit-teleop makes
  // its reader first) but may match a little after them, so while no recorder is matched the
  // samples are held (the robot keeps driving: the control loop never waits for a recorder),
  // for at most this long after training starts, and written in order once one matches.
  // Samples written with none matched after that are counted.
  constexpr auto kMaxHoldForRecorder = std::chrono::seconds(2);
  std::vector<msg::TrainingSample> held_samples;
  Clock::time_point training_since{};
  bool was_training = false;
  bool warned_no_recorder = false;
  std::uint64_t training_unrecorded = 0;
  const auto write_held_samples = [&] {
    if (training_out.matched() == 0) training_unrecorded += held_samples.size();
    for (const auto& held : held_samples) training_out.write(held);
    held_samples.clear();
  };
  // A teammate not heard from (pose or status) for the pose liveliness lease (the lease every
  // pose writer offers, pose_writer in the XML profiles) while this robot plays on is gone: its
  // process died or its link is down. It leaves the world model at once and comes back with its
  // next pose. (Fast DDS 2.9 does not report lapsed writers to these best-effort readers, so the
  // lease is kept here; two streams at 10 Hz each keep a lossy link from looking dead. Not in
  // lockstep: there the sim waits for every agent, and a slow one must not be dropped.)
  const auto& lease_qos = pose_out.raw()->get_qos().liveliness().lease_duration;
  const auto pose_lease = std::chrono::duration_cast<Clock::duration>(
      std::chrono::seconds(lease_qos.seconds) + std::chrono::nanoseconds(lease_qos.nanosec));
  std::map<std::string, Clock::time_point> mate_heard_at;
  // The newest tick each teammate was heard of. A status (not a waited-on topic, so taken at
  // this robot's next wake-up, up to a tick after it came) is a sign of life only for a tick
  // newer than that: the status a teammate sends just after its pose must not move its
  // last-heard time a tick later (a killed teammate was then noticed at 350 ms, not 250).
  std::map<std::string, std::uint64_t> mate_heard_tick;
  Clock::time_point stepped_at{};
  msg::AgentStatus last_status;
  bool waking_on_poses = true;  // see wake_on_poses
  // More sensing than this waiting means the agent is behind: the oldest goes.
  constexpr std::size_t kMaxPending = 8;

  while (!contract::shutdown_requested() && !finished) {
    auto wait =
        pending.empty() ? std::chrono::microseconds(200000) : std::chrono::microseconds(2000);
    for (const auto& [id, at] : mate_heard_at) {  // wake when a teammate's lease ends
      const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
          at + pose_lease - Clock::now() + std::chrono::milliseconds(1));
      wait = std::clamp(left, std::chrono::microseconds(0), wait);
    }
    const bool republishing =
        lockstep && !recent_poses.empty() && Clock::now() - stepped_at < kMateGoneLockstep;
    if (republishing) {
      const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
          republish_at - Clock::now() + std::chrono::milliseconds(1));
      wait = std::clamp(left, std::chrono::microseconds(0), wait);
    }
    // In lockstep a teammate's pose is needed only with the next sensing, and it is taken
    // then: it wakes this robot only while a tick waits for it (six wake-ups a tick fewer
    // for a team of three). In real time every pose wakes it (its lease, mate_heard_at).
    const bool wake_on_poses = !lockstep || waiting_for_mates_since != Clock::time_point{};
    if (wake_on_poses != waking_on_poses) {
      waiter.wake_on_data(*team_poses, wake_on_poses);
      waking_on_poses = wake_on_poses;
    }
    waiter.wait(wait);
    game->take([&](const msg::GameState& g) {
      if (g.phase() == msg::PHASE_FINISHED) finished = true;
      lockstep = g.lockstep();
      std::vector<std::string> roster;
      for (const auto& p : g.players()) {
        const std::string id = p.robot_id().to_string();
        if (id != robot && p.team() == static_cast<std::uint8_t>(team)) roster.push_back(id);
      }
      for (const auto& id : mates.set_roster(std::move(roster))) core.world().forget_teammate(id);
      if (lockstep && statuses) {
        participant.close(statuses);
      } else if (!lockstep && !statuses) {
        statuses = participant.reader(topics::kAgentStatus);
      }
      if (!roster_known) spdlog::debug("agent {}: roster of {} players", robot, g.players().size());
      roster_known = true;
    });
    team_poses->take([&](const msg::PoseEstimate& p) {
      if (p.robot_id() != robot && p.team() == static_cast<std::uint8_t>(team)) {
        mate_heard_at[p.robot_id()] = Clock::now();
        mate_heard_tick[p.robot_id()] = p.tick();  // ticks start again with an episode
        mates.add(p);
      }
    });
    if (statuses)
      statuses->take([&](const msg::AgentStatus& st) {
        if (const auto it = mate_heard_at.find(st.robot_id()); it != mate_heard_at.end()) {
          auto& heard = mate_heard_tick[st.robot_id()];
          if (st.tick() > heard) {  // news: its pose of that tick was lost or is late
            heard = st.tick();
            it->second = Clock::now();
          }
        }
      });
    for (auto it = mate_heard_at.begin(); it != mate_heard_at.end();) {
      const auto now = Clock::now();
      if (lockstep || now - it->second <= pose_lease || now - stepped_at > pose_lease) {
        ++it;
        continue;
      }
      spdlog::info("agent {}: teammate {} lost (silent for {} ms)", robot, it->first,
                   std::chrono::duration_cast<std::chrono::milliseconds>(now - it->second).count());
      mates.forget(it->first);
      mate_heard_tick.erase(it->first);
      core.world().forget_teammate(it->first);
      it = mate_heard_at.erase(it);
      last_status.teammates_known(static_cast<std::uint16_t>(core.world().teammates().size()));
      status_out.write(last_status);  // tell the team now, not at the next tick
    }
    teleop->take([&](const msg::TeleopCommand& t) {
      if (t.robot_id() != robot) return;
      if (trainer && t.sequence_number() < trainer->sequence_number() &&
          t.stamp() <= trainer->stamp()) {
        return;  // older than what we have
      }
      trainer = t;
      trainer_at = Clock::now();
    });
    sensing->take_swappable([&](msg::RobotSensing& s) {
      if (s.robot_id() != robot) return;
      if (first_sensing_at == Clock::time_point{}) first_sensing_at = Clock::now();
      // Ticks far behind the last one answered: a new sim bridge (it restarted), not a
      // late sample; start over as if new.
      if (answered_any && s.episode() == episode && s.tick() + 5 < last_tick) {
        spdlog::info("agent {}: sensing restarted at tick {} (was {}): a new sim bridge", robot,
                     s.tick(), last_tick);
        answered_any = false;
        episode = UINT32_MAX;
        pending.clear();
      }
      pending.push_swapping(s);
      if (pending.size() > kMaxPending) pending.pop_front();
    });
    while (!pending.empty()) {
      // Not a copy (a camera image is 100 KB): the sample leaves `pending` once answered, and
      // nothing below adds to `pending` meanwhile.
      const msg::RobotSensing& s = pending.front();
      if (answered_any && s.episode() == episode && s.tick() <= last_tick) {
        if (s.tick() == last_tick) cmd_out.write(last_cmd);  // the sim re-asked: same answer
        pending.pop_front();
        continue;
      }
      const auto now = Clock::now();
      const std::uint64_t first_tick = s.episode() != episode ? s.tick() : episode_first_tick;
      // The referee's game state names the players (wait for it a little; in lockstep the sim
      // has it acknowledged before the first episode).
      if (!roster_known) {
        if (now - first_sensing_at < kMaxWaitForRoster) break;
        if (expired_roster++ == 0) {
          spdlog::warn("agent {}: no game state (roster) {} ms after the first sensing: going on",
                       robot, kMaxWaitForRoster.count());
        }
      }
      // Teammates' previous-tick poses (in the sim's warm-up, discovery may still lose some:
      // a short wait there, as in real time).
      const bool exact = lockstep && s.episode() != msg::WARM_UP_EPISODE;
      const std::string missing = s.tick() <= first_tick ? std::string()
                                  : exact                ? mates.missing_at(s.tick() - 1)
                                  : mates.have_tick(s.tick() - 1, first_tick)
                                      ? std::string()
                                      : std::string("a teammate");
      if (!missing.empty()) {
        if (waiting_for_mates_since == Clock::time_point{}) waiting_for_mates_since = now;
        if (now - waiting_for_mates_since <
            (exact ? std::chrono::duration_cast<Clock::duration>(kMateGoneLockstep)
                   : std::chrono::duration_cast<Clock::duration>(kMaxWaitForMatesRealTime))) {
          break;
        }
        if (s.episode() != msg::WARM_UP_EPISODE) ++expired_mates;  // the warm-up is thrown away
        if (exact) {
          spdlog::error(
              "agent {}: tick {}: no pose of tick {} from {} after {} s: going on without it; "
              "this lockstep run no longer replays",
              robot, s.tick(), s.tick() - 1, missing, kMateGoneLockstep.count());
        } else {
          spdlog::debug("agent {}: tick {} without every teammate's previous pose", robot,
                        s.tick());
        }
      }
      waiting_for_mates_since = Clock::time_point{};
      // A scripted trainer in lockstep answers every tick: wait for its command. Not on an
      // episode's first tick: the trainer sees a new episode only in the truth that follows
      // that tick, so it cannot have answered it; the robot stands for that one tick.
      const bool scripted = trainer && trainer->training() && trainer->tick() > 0;
      const bool expected = config.expect_trainer && s.episode() != msg::WARM_UP_EPISODE;
      const bool trainer_behind = !trainer || trainer->tick() < s.tick();
      const bool trainer_cannot_know =
          (scripted || expected) && trainer_behind && s.tick() <= first_tick;
      // (A person's commands carry tick 0: once one is heard, the robot takes the newest.)
      if ((scripted || (expected && !trainer)) && trainer_behind && s.tick() > first_tick) {
        if (waiting_for_trainer_since == Clock::time_point{}) waiting_for_trainer_since = now;
        if (now - waiting_for_trainer_since < max_wait_for_trainer) break;
        ++expired_trainer;
        spdlog::log(lockstep ? spdlog::level::warn : spdlog::level::debug,
                    "agent {}: tick {} without the trainer's command after {} ms: going on", robot,
                    s.tick(), max_wait_for_trainer.count());
      }
      waiting_for_trainer_since = Clock::time_point{};
      if (s.episode() != episode) {
        episode = s.episode();
        core.start_episode(s.episode_seed());
        episode_first_tick = s.tick();
        spdlog::debug("agent {}: episode {}", robot, episode);
      }
      if (s.tick() > episode_first_tick)
        mates.for_each_at_or_before(s.tick() - 1, [&](const msg::PoseEstimate& p) {
          // Only this episode's poses, from the previous tick. A stamp far ahead of our own
          // clock would freeze the teammate (later poses look out of order): not believed.
          if (p.tick() < episode_first_tick) return;
          if (p.stamp() > s.stamp() + kMaxTeammateClockLead_s) return;
          world_model::Teammate t;
          t.id = p.robot_id();
          t.pose = {p.pose().x(), p.pose().y(), p.pose().theta()};
          t.position_sigma_m = std::sqrt(p.covariance()[0] + p.covariance()[4]);
          t.has_ball = p.has_ball();
          t.stamp_s = p.stamp();
          std::optional<world_model::BallBelief> b;
          if (p.ball_seen()) {
            b = world_model::BallBelief{{p.ball_x(), p.ball_y()}, p.stamp() - p.ball_age(), false};
          }
          core.world().update_teammate(t, b);
        });
      agent::Perception perceived = to_perception(s);
      perceive(s, detector, detections, perceived);
      arbiter::Decision d = core.step(perceived);
      arbiter::Decision label;  // in training mode: the trainer's command, for the log
      const bool training = trainer && trainer->training() &&
                            (trainer->tick() > 0 || Clock::now() - trainer_at < kTrainerStale);
      if (trainer_cannot_know) {
        d = arbiter::Decision{};
        d.explain({"training", "trainer (new episode)", 1.0, -1, 0.0});
      } else if (training) {
        // The trainer's command is the recorded output; it drives unless the robot corrects
        // its own driving (corrective training) and the two agree.
        arbiter::Decision t;
        t.forward = trainer->forward();
        t.strafe = trainer->strafe();
        t.turn = trainer->turn();
        t.action = static_cast<arbiter::Action>(trainer->action());
        label = t;
        agent::TrainingChoice choice = agent::choose_training_command(d, t, config.corrective);
        d = choice.executed;
        if (choice.trainer_drives) {
          d.activation_count = 0;
          d.explain(
              {"training", config.corrective ? "trainer (correction)" : "trainer", 1.0, -1, 0.0});
        } else {
          d.explain({"training", "own (trainer agrees)", 0.0, -1, 0.0});
        }
      }
      const auto& est = core.estimate();

      msg::PoseEstimate pose;
      pose.robot_id(robot);
      pose.team(static_cast<std::uint8_t>(team));
      pose.tick(s.tick());
      pose.stamp(s.stamp());
      pose.pose().x(est.pose.x);
      pose.pose().y(est.pose.y);
      pose.pose().theta(est.pose.theta);
      for (int i = 0; i < 9; ++i) pose.covariance()[i] = est.covariance(i / 3, i % 3);
      pose.has_ball(core.world().holding_ball());
      if (const auto& ball = core.world().ball()) {
        pose.ball_seen(true);
        pose.ball_x(ball->position.x);
        pose.ball_y(ball->position.y);
        pose.ball_age(static_cast<float>(core.world().ball_age_s()));
      }
      if (drop_pose_every == 0 || s.tick() % drop_pose_every != 0) {
        pose_out.write(pose);
      } else {
        ++poses_left_out;
      }
      recent_poses.push_back(pose);
      if (recent_poses.size() > 2) recent_poses.pop_front();
      republish_at = Clock::now() + kRepublishPosesAfter;

      msg::MotionCommand cmd;
      cmd.robot_id(robot);
      cmd.tick(s.tick());
      cmd.stamp(s.stamp());
      set_motion(cmd, d);
      cmd_out.write(cmd);
      if (spdlog::should_log(spdlog::level::trace)) {
        std::string why;
        for (std::size_t i = 0; i < d.activation_count; ++i) {
          why +=
              fmt::format(" {}({})w{:.2f}#{}", d.activations[i].name, d.activations[i].bound_object,
                          d.activations[i].weight, d.activations[i].case_id);
        }
        spdlog::trace("tick {} holding {} behaviours{}", s.tick(), core.world().holding_ball(),
                      why);
      }
      spdlog::trace("tick {} pose {} {} {} cmd {} {} {} {} mates {} ball {}", s.tick(), est.pose.x,
                    est.pose.y, est.pose.theta, cmd.forward(), cmd.strafe(), cmd.turn(),
                    cmd.action(), core.world().teammates().size(),
                    core.world().ball() ? core.world().ball()->position.x : -99.0);
      last_cmd = cmd;
      last_tick = s.tick();
      answered_any = true;

      msg::AgentStatus status;
      status.robot_id(robot);
      status.tick(s.tick());
      status.stamp(s.stamp());
      status.mode(training ? "training" : "auto");
      status.controller(core.controller_name());
      for (std::size_t i = 0; i < d.activation_count; ++i) {
        msg::BehaviorActivation a;
        a.name(std::string(d.activations[i].name));
        a.bound_object(std::string(d.activations[i].bound_object));
        a.weight(static_cast<float>(d.activations[i].weight));
        a.case_id(d.activations[i].case_id);
        a.case_distance(static_cast<float>(d.activations[i].case_distance));
        status.behaviors().push_back(a);
      }
      set_motion(status, d);
      status.teammates_known(static_cast<std::uint16_t>(core.world().teammates().size()));
      status.rejected_samples(static_cast<std::uint32_t>(
          sensing->rejected() + team_poses->rejected() + game->rejected() + teleop->rejected()));
      status.pose_error_hint(static_cast<float>(core.world().self_sigma_m()));
      status_out.write(status);
      if (s.tick() % kParticlesEveryTicks == 0 && particles_out.matched() > 0) {
        particles_out.write(particle_sample(core.filter(), robot, s));
      }
      last_status = status;
      stepped_at = Clock::now();
      if (training && !was_training) training_since = Clock::now();
      was_training = training;
      if (training) {
        held_samples.push_back(
            training_sample(core, s, label, trainer->behavior().to_string(), ++training_seq));
        const bool holding_on = Clock::now() - training_since < kMaxHoldForRecorder;
        if (training_out.matched() > 0 || !holding_on) {
          if (training_out.matched() == 0 && !warned_no_recorder) {
            spdlog::warn("agent {}: training, but no recorder (a reader of {}) matched after {} s",
                         robot, contract::topic_name(topics::kTrainingSample, robot),
                         kMaxHoldForRecorder.count());
            warned_no_recorder = true;
          }
          write_held_samples();
        }
      } else if (!held_samples.empty()) {
        write_held_samples();  // training ended before a recorder matched
      }
      pending.pop_front();  // s is gone from here
    }
    if (republishing && Clock::now() >= republish_at) {
      for (const auto& p : recent_poses) pose_out.write(p);
      republish_at = Clock::now() + kRepublishPosesAfter;
    }
  }
  const auto rejected =
      sensing->rejected() + team_poses->rejected() + game->rejected() + teleop->rejected();
  if (drop_pose_every > 0) {
    spdlog::info("agent {}: {} poses left out (TACIT_TEST_DROP_POSE_EVERY={})", robot,
                 poses_left_out, drop_pose_every);
  }
  training_unrecorded += held_samples.size();
  if (training_unrecorded > 0) {
    spdlog::warn("agent {}: {} of {} training samples sent with no recorder matched (lost)", robot,
                 training_unrecorded, training_seq);
  }
  const int expired = expired_roster + expired_mates + expired_trainer;
  spdlog::log(expired > 0 && lockstep ? spdlog::level::warn : spdlog::level::info,
              "agent {}: {} after tick {}; {} invalid samples rejected; waits run out: {} "
              "(roster {}, teammates' poses {}, trainer {})",
              robot, finished ? "game finished" : "stopped", last_tick, rejected, expired,
              expired_roster, expired_mates, expired_trainer);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  tacit::contract::install_shutdown_handler();
  CLI::App app{"tacit-agent: one robot of a Tacit team (localisation, world model, control)"};
  std::string robot, team_str, config, log_level = "info";
  std::string colour_table = tacit::perception::ColourTable::shipped();
  app.add_option("--robot", robot, "robot id, e.g. r1 ([a-z0-9_]{1,16})")->required();
  app.add_option("--team", team_str, "blue or yellow")->required();
  app.add_option("--config", config, "agent configuration YAML")->required();
  app.add_option("--colour-table", colour_table,
                 "colour table YAML for camera images (default: the shipped one)");
  tacit::contract::cli::add_log_level(app, log_level);
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-agent")) return *status;
  tacit::contract::shell::start_logging(log_level, "agent " + robot);

  if (!tacit::contract::valid_robot_id(robot)) {
    fmt::print(stderr, "tacit-agent: --robot '{}': must match [a-z0-9_]{{1,16}}\n", robot);
    return tacit::kExitBadInput;
  }
  const auto team = tacit::parse_team(team_str);
  if (!team) {
    fmt::print(stderr, "tacit-agent: --team '{}': must be blue or yellow\n", team_str);
    return tacit::kExitBadInput;
  }
  return tacit::contract::shell::run_reporting_errors(
      "tacit-agent", [&] { return run(robot, *team, config, colour_table); });
}
