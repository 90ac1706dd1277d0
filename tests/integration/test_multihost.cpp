// Several hosts, lossy links and faults (issue 6, parts 1-3). Every robot's agent and the
// sim bridge run on hosts of their own (network namespaces this test makes, see netlab.hpp),
// talk UDP only (profile tacit_multihost) and discover each other through a Fast DDS
// Discovery Server (`fastdds discovery`) on the sim's host. The test observes from a host of
// its own on a clean link.
//
// Figures printed as "figure: name=value" lines are collected by deploy/multihost_eval.sh.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "domain.hpp"
#include "netlab.hpp"
#include "process.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/eval/report.hpp"
#include "tacit/geometry.hpp"

namespace tacit::testing {
namespace {

// Timing targets (300 ms to notice a lost teammate or to stop on stale commands, 2 s to
// rejoin) are figures measured by deploy/bench.sh over repeated runs of these tests; here the
// outcome is checked against a bound a loaded CI machine still meets (the brief: speed in
// benchmarks, behaviour in tests).
constexpr double kBehaviourBound_ms = 1000.0;

namespace topics = tacit::contract::topics;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Domains come from domain.hpp's lock files (claim_domain), never from the pid alone: one from
// the pid met another run's sim under load (Signals: the teleop got a lockstep eval's truth,
// ticks 138514..., and ended early).
double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

// WiFi-like links of issue 6: 20 % loss, 30 ms delay, 10 ms jitter, each direction.
const LinkImpairment kLossy{0.20, 30.0, 10.0};

struct Robot {
  std::string id, team, config;
};

class MultiHostRun {
 public:
  explicit MultiHostRun(const std::string& scenario,
                        std::map<std::string, LinkImpairment> links = {})
      : lab_({"sim", "r1", "r2", "r3", "obs"}, std::move(links)),
        scenario_(deploy_dir() + "/scenarios/" + scenario) {
    dir_ = fresh_test_dir("tacit_mh");
    server_ = lab_.address("sim") + ":11811";
    // The robots of the scenario, as deploy/tacit launch finds them.
    const std::string list = dir_ + "/robots.txt";
    ChildProcess print({build_dir() + "/bin/tacit-sim", "--scenario", scenario_, "--print-robots"},
                       {}, list);
    if (print.wait_for(10s) != 0) throw std::runtime_error("tacit-sim --print-robots failed");
    std::istringstream in(read_file(list));
    for (Robot r; in >> r.id >> r.team >> r.config;) robots_.push_back(r);
    std::printf("links: %s\n", lab_.link_mode().c_str());
  }

  NetLab& lab() { return lab_; }
  const std::string& dir() const { return dir_; }
  const std::vector<Robot>& robots() const { return robots_; }
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain_)},
            {"TACIT_DDS_PROFILE", profile_},
            {"TACIT_DISCOVERY_SERVER", server_},
            {"TACIT_BUILD_DIR", build_dir()}};
  }
  std::unique_ptr<ChildProcess> start(const std::string& host, std::vector<std::string> argv,
                                      const std::string& log) const {
    std::vector<std::string> full = lab_.on(host);
    full.insert(full.end(), argv.begin(), argv.end());
    return std::make_unique<ChildProcess>(full, env(), dir_ + "/" + log);
  }
  std::unique_ptr<ChildProcess> discovery_server() const {
    return start("sim",
                 {"fastdds", "discovery", "-i", "0", "-l", lab_.address("sim"), "-p", "11811"},
                 "discovery.log");
  }
  std::unique_ptr<ChildProcess> sim(std::vector<std::string> extra,
                                    const std::string& log = "sim.log") const {
    std::vector<std::string> argv = {build_dir() + "/bin/tacit-sim", "--scenario", scenario_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return start("sim", argv, log);
  }
  std::unique_ptr<ChildProcess> agent(const Robot& r, const std::string& log_suffix = "") const {
    return start(r.id,
                 {build_dir() + "/bin/tacit-agent", "--robot", r.id, "--team", r.team, "--config",
                  r.config, "--log-level", "info"},
                 "agent_" + r.id + log_suffix + ".log");
  }
  std::map<std::string, std::unique_ptr<ChildProcess>> agents() const {
    std::map<std::string, std::unique_ptr<ChildProcess>> out;
    for (const auto& r : robots_) out[r.id] = agent(r);
    return out;
  }
  std::string logs() const {
    std::string out;
    for (const auto& f : std::filesystem::directory_iterator(dir_)) {
      if (f.path().extension() != ".log") continue;
      std::string text = read_file(f.path());
      if (text.size() > 3000) text = "..." + text.substr(text.size() - 3000);
      out += "--- " + f.path().filename().string() + "\n" + text;
    }
    return out;
  }
  int domain() const { return domain_; }
  const std::string& server() const { return server_; }
  const std::string& profile() const { return profile_; }
  // Simple (multicast) discovery instead of the discovery server.
  void use_multicast_discovery() { profile_ = "tacit_multihost_multicast"; }

 private:
  NetLab lab_;
  std::string scenario_;
  std::string dir_;
  std::string server_;
  std::vector<Robot> robots_;
  int domain_ = claim_domain(57);
  std::string profile_ = "tacit_multihost";
};

// The test's own participant, on the observer host.
struct Observer {
  explicit Observer(MultiHostRun& run)
      : enter(run.lab().ns("obs")),
        participant(options(run)),
        statuses(participant.reader(topics::kAgentStatus)),
        truth(participant.reader(topics::kSimTruth)) {
    for (const auto& r : run.robots()) commands[r.id] = participant.reader(topics::kCommand, r.id);
  }
  static contract::ParticipantOptions options(const MultiHostRun& run) {
    setenv("TACIT_DISCOVERY_SERVER", run.server().c_str(), 1);
    return {.name = "test_observer", .profile = run.profile(), .domain_id = run.domain()};
  }
  EnterNetns enter;
  contract::Participant participant;
  std::unique_ptr<contract::Reader<msg::AgentStatus>> statuses;
  std::unique_ptr<contract::Reader<msg::SimTruth>> truth;
  std::map<std::string, std::unique_ptr<contract::Reader<msg::MotionCommand>>> commands;

  // Takes every robot's commands, noting in `last_motion` when each last commanded motion.
  void take_motion(std::map<std::string, Clock::time_point>& last_motion) {
    for (auto& [id, r] : commands) {
      r->take([&, id = id](const msg::MotionCommand& c) {
        if (moving(c)) last_motion[id] = Clock::now();
      });
    }
  }
  static bool moving(const msg::MotionCommand& c) {
    return std::abs(c.forward()) > 1e-3 || std::abs(c.strafe()) > 1e-3 || std::abs(c.turn()) > 1e-3;
  }
};

// Polls `step` every 2 ms until it returns true or `timeout` passes; returns whether it did.
template <typename F>
bool poll_until(std::chrono::milliseconds timeout, F&& step) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    if (step()) return true;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

// Waits until the observer's status reader has matched every agent's status writer. A
// lockstep run on detections may end in a few seconds: started before the observer (a client
// of the same discovery server, in its own namespace) has discovered the agents, it can end
// before the observer hears one status (seen once under load: a 3.9 s run, nothing heard, so
// "no teammate known"). The sim's own warm-up waits for the agents, not for the observer.
bool observer_sees_agents(Observer& obs, std::size_t agents, std::chrono::milliseconds timeout) {
  return poll_until(timeout, [&] { return obs.statuses->matched() >= static_cast<int>(agents); });
}

// The most teammates each robot's status reported knowing, until the sim ends (or `timeout`).
std::map<std::string, int> teammates_known_until_done(Observer& obs, ChildProcess& sim,
                                                      std::chrono::milliseconds timeout) {
  std::map<std::string, int> most{{"r1", 0}, {"r2", 0}, {"r3", 0}};
  poll_until(timeout, [&] {
    obs.statuses->take([&](const msg::AgentStatus& s) {
      most[s.robot_id()] = std::max<int>(most[s.robot_id()], s.teammates_known());
    });
    return !sim.running();
  });
  return most;
}

#define SKIP_WITHOUT_NETNS()                                  \
  do {                                                        \
    if (const auto why = NetLab::unavailable(); !why.empty()) \
      GTEST_SKIP() << "no network namespaces: " << why;       \
  } while (0)

// Test 2 across hosts in lockstep: the same episodes as on one machine, so every sample the
// run depends on crossed the test network.
TEST(MultiHost, Test2AcrossHostsThroughTheDiscoveryServerPlaysAsOnOneMachine) {
  SKIP_WITHOUT_NETNS();
  MultiHostRun run("test2_detections.yaml");
  EXPECT_EQ(run.lab().link_mode(), "bridge");
  Observer obs(run);
  auto server = run.discovery_server();
  auto agents = run.agents();
  ASSERT_TRUE(observer_sees_agents(obs, agents.size(), 60s))
      << "the observer never matched every agent's status writer\n"
      << run.logs();
  const std::string report = run.dir() + "/report.json";
  auto sim = run.sim({"--episodes", "3", "--seed", "5", "--report", report});
  const auto max_teammates = teammates_known_until_done(obs, *sim, 180s);
  const auto code = sim->wait_for(1s);
  ASSERT_TRUE(code) << "the sim did not finish\n" << run.logs();
  ASSERT_EQ(*code, 0) << run.logs();
  for (auto& [id, a] : agents) {
    EXPECT_EQ(a->wait_for(5s), 0) << "agent " << id << "\n" << run.logs();
    EXPECT_GT(run.lab().frames_to(id), 100) << "hardly anything reached " << id;
  }
  EXPECT_EQ(max_teammates.at("r1"), 1);
  EXPECT_EQ(max_teammates.at("r2"), 1);
  const std::string json = read_file(report);
  EXPECT_NE(json.find("\"episodes\": 3"), std::string::npos) << json;

  // The same seed on one machine (localhost profile) gives the same episodes.
  const std::string local_report = run.dir() + "/local.json";
  ChildProcess local(
      {deploy_dir() + "/tacit", "launch", deploy_dir() + "/scenarios/test2_detections.yaml",
       "--episodes", "3", "--seed", "5", "--report", local_report},
      {{"TACIT_DOMAIN_ID", std::to_string(claim_domain(1))}, {"TACIT_BUILD_DIR", build_dir()}},
      run.dir() + "/local_launch.txt");
  ASSERT_EQ(local.wait_for(180s), 0) << read_file(run.dir() + "/local_launch.txt");
  const std::string local_json = read_file(local_report);
  EXPECT_EQ(json.substr(json.find("\"results\"")),
            local_json.substr(local_json.find("\"results\"")));
}

// The same with simple multicast discovery and no server.
TEST(MultiHost, Test2AcrossHostsWithMulticastDiscovery) {
  SKIP_WITHOUT_NETNS();
  MultiHostRun run("test2_detections.yaml");
  run.use_multicast_discovery();
  Observer obs(run);
  auto agents = run.agents();
  ASSERT_TRUE(observer_sees_agents(obs, agents.size(), 60s))
      << "the observer never matched every agent's status writer\n"
      << run.logs();
  const std::string report = run.dir() + "/report.json";
  auto sim = run.sim({"--episodes", "2", "--seed", "5", "--report", report});
  const auto max_teammates = teammates_known_until_done(obs, *sim, 180s);
  ASSERT_EQ(sim->wait_for(1s), 0) << run.logs();
  for (auto& [id, a] : agents) EXPECT_EQ(a->wait_for(5s), 0) << id << "\n" << run.logs();
  EXPECT_EQ(max_teammates.at("r1"), 1);
  EXPECT_EQ(max_teammates.at("r2"), 1);
  EXPECT_NE(read_file(report).find("\"episodes\": 2"), std::string::npos);
}

// Test 2 (detections) in real time with every robot's link lossy (20 % loss, 30 ms +- 10 ms, each
// way; a robot-to-robot sample crosses two such links). A handful of episodes cannot show a rate;
// the test fails when they show it is clearly below the clean game's (Wilson 95 % upper bound under
// the clean rate's lower bound), and deploy/multihost_eval.sh measures the rate over many episodes.
// The clean game, lockstep on one machine against the session-9 defender: test2_detections 200
// episodes, 0.750 [0.686, 0.805] seed 1, 0.740 [0.675, 0.796] seed 2 (it was 0.80 against the
// weaker one, the bound this test used then). The episodes played are seed 1's first four, which
// score 4 of 4 clean (deploy/tacit eval deploy/scenarios/test2_detections.yaml --episodes 4
// --seed 1); seed 11's, used before, scored 1 of 4 and after the held-ball constraint 0 of 4, so
// the test failed with no loss at all. Re-check this when the attackers change.
constexpr double kCleanRateLowerBound = 0.675;
// An episode that times out (60 s) takes about 80 s of wall time through the link emulator.
TEST(LossyLinks, Test2KeepsPlayingUnderLossDelayAndJitter) {
  SKIP_WITHOUT_NETNS();
  const int episodes = env_int("TACIT_MULTIHOST_EPISODES", 4);
  const int seed = env_int("TACIT_MULTIHOST_SEED", 1);
  MultiHostRun run("test2_detections.yaml", {{"r1", kLossy}, {"r2", kLossy}, {"r3", kLossy}});
  Observer obs(run);
  auto server = run.discovery_server();
  auto agents = run.agents();
  const std::string report = run.dir() + "/report.json";
  auto sim = run.sim(
      {"--episodes", std::to_string(episodes), "--seed", std::to_string(seed), "--report", report});
  std::map<std::string, int> ticks_with_mate, ticks;
  long rss_kb_first = 0, rss_kb_max = 0;
  const auto started = Clock::now();
  poll_until(std::chrono::seconds(100 * episodes + 30), [&] {
    obs.statuses->take([&](const msg::AgentStatus& s) {
      ++ticks[s.robot_id()];
      ticks_with_mate[s.robot_id()] += s.teammates_known() > 0;
    });
    // Queues stay bounded: the agents' memory after the first 10 s against later.
    if (Clock::now() - started > 10s) {
      long rss = 0;
      for (auto& [id, a] : agents) {
        std::ifstream status("/proc/" + std::to_string(a->pid()) + "/status");
        for (std::string line; std::getline(status, line);) {
          if (line.rfind("VmRSS:", 0) == 0) rss += std::atol(line.c_str() + 6);
        }
      }
      if (rss_kb_first == 0) rss_kb_first = rss;
      rss_kb_max = std::max(rss_kb_max, rss);
    }
    return !sim->running();
  });
  const auto code = sim->wait_for(1s);
  ASSERT_TRUE(code) << "the sim did not finish\n" << run.logs();
  ASSERT_EQ(*code, 0) << run.logs();
  const std::string json = read_file(report);
  const int n = std::stoi(json.substr(json.find("\"episodes\": ") + 12));
  const int goals = std::stoi(json.substr(json.find("\"goals\": ") + 9));
  ASSERT_EQ(n, episodes) << json;
  const auto ci = eval::wilson_interval(goals, n);
  const auto* em = run.lab().emulator();
  std::printf("figure: lossy_success=%d/%d rate=%.3f ci95=%.3f,%.3f links=%s\n", goals, n,
              static_cast<double>(goals) / n, ci.lo, ci.hi, run.lab().link_mode().c_str());
  if (em) {
    const auto c = em->counters(1);  // r1's link
    std::printf("figure: r1_link uplink_loss=%.3f (%llu frames) downlink_loss=%.3f (%llu frames)\n",
                static_cast<double>(c.lost_in) / std::max<std::uint64_t>(1, c.in),
                static_cast<unsigned long long>(c.in),
                static_cast<double>(c.lost_out) / std::max<std::uint64_t>(1, c.towards),
                static_cast<unsigned long long>(c.towards));
    EXPECT_GT(c.lost_in, 0u) << "the emulator lost nothing";
  }
  std::printf("figure: agents_rss_kb first=%ld max=%ld\n", rss_kb_first, rss_kb_max);
  EXPECT_GE(ci.hi, kCleanRateLowerBound) << goals << " goals in " << n << " episodes\n" << json;
  // Teammates stayed in each other's world models most of the time despite the loss.
  for (const std::string id : {"r1", "r2"}) {
    ASSERT_GT(ticks[id], 0) << id;
    EXPECT_GT(static_cast<double>(ticks_with_mate[id]) / ticks[id], 0.8) << id;
  }
  EXPECT_LT(rss_kb_max, rss_kb_first + 30 * 1024) << "the agents' memory grew";
  for (auto& [id, a] : agents) EXPECT_EQ(a->wait_for(5s), 0) << id << "\n" << run.logs();
}

// A robot whose commands go stale stands still within 300 ms, and moves again when they come
// back: its agent is frozen (SIGSTOP) and thawed, on the lossy network.
TEST(LossyLinks, StaleCommandsStopTheRobotAndFreshOnesMoveItAgain) {
  SKIP_WITHOUT_NETNS();
  MultiHostRun run("test2_detections.yaml", {{"r1", kLossy}, {"r2", kLossy}, {"r3", kLossy}});
  Observer obs(run);
  auto server = run.discovery_server();
  auto agents = run.agents();
  auto sim = run.sim({"--clock", "realtime", "--episodes", "1000", "--seed", "3"});
  // r1's truth pose per tick, and when the observer got it.
  struct Seen {
    std::uint64_t tick;
    double x, y, theta;
    Clock::time_point at;
  };
  std::vector<Seen> r1;
  Clock::time_point last_cmd{};
  std::uint64_t cmds = 0;
  auto pump = [&] {
    obs.truth->take([&](const msg::SimTruth& t) {
      for (const auto& rt : t.robots()) {
        if (rt.robot_id() == "r1") {
          r1.push_back({t.tick(), rt.pose().x(), rt.pose().y(), rt.pose().theta(), Clock::now()});
        }
      }
    });
    obs.commands["r1"]->take([&](const msg::MotionCommand& c) {
      ++cmds;
      last_cmd = Clock::now();
      (void)c;
    });
  };
  auto moved = [](const Seen& a, const Seen& b) {
    return std::hypot(b.x - a.x, b.y - a.y) > 1e-4 || std::abs(b.theta - a.theta) > 1e-4;
  };
  // r1's pace: its median step per tick in the second before `until` (test 2 crowds the ball,
  // so a stopped robot still gets pushed: "still" is moving less than a third of its pace).
  auto step = [](const Seen& a, const Seen& b) {
    return std::hypot(b.x - a.x, b.y - a.y) + 0.1 * std::abs(wrap_angle(b.theta - a.theta));
  };
  auto pace_before = [&](Clock::time_point until) -> std::optional<double> {
    std::vector<double> pace;
    for (std::size_t i = 1; i < r1.size(); ++i) {
      if (r1[i].at > until - 1s && r1[i].at <= until) pace.push_back(step(r1[i - 1], r1[i]));
    }
    if (pace.size() < 5) return std::nullopt;
    std::nth_element(pace.begin(), pace.begin() + pace.size() / 2, pace.end());
    return pace[pace.size() / 2];
  };
  // Play until r1 has walked for the last second (it may stand a while in the game: stopped
  // for a robot in its way, or waiting for the ball), then freeze its agent.
  ASSERT_TRUE(poll_until(60s, [&] {
    pump();
    if (cmds <= 30 || r1.size() <= 30 || !moved(r1[r1.size() - 2], r1.back())) return false;
    const auto pace = pace_before(Clock::now());
    return pace && *pace > 0.003;
  })) << run.logs();
  agents["r1"]->signal(SIGSTOP);
  const auto frozen_at = Clock::now();
  poll_until(1500ms, [&] {
    pump();
    return false;
  });
  // r1 stood still from the end of the last period it walked in before its first still one.
  const auto pace = pace_before(frozen_at);
  ASSERT_TRUE(pace);
  const double walk = *pace;
  ASSERT_GT(walk, 0.003) << "r1 was not walking when its agent was frozen";
  auto walks = [&](const Seen& a, const Seen& b) { return step(a, b) > walk / 3; };
  ASSERT_GT(last_cmd, frozen_at - 1s);
  std::size_t first_still = 0;
  for (std::size_t i = 1; i < r1.size() && first_still == 0; ++i) {
    if (r1[i].at > last_cmd && !walks(r1[i - 1], r1[i])) first_still = i;
  }
  ASSERT_GT(first_still, 0u) << "r1 never stood still with its agent frozen";
  const double stop_ms = std::max(0.0, ms_between(last_cmd, r1[first_still - 1].at));
  int still = 0, after = 0;
  for (std::size_t i = first_still; i < r1.size(); ++i, ++after) still += !walks(r1[i - 1], r1[i]);
  EXPECT_GE(still * 10, after * 8)
      << "r1 walked in " << after - still << " of " << after << " ticks with its agent frozen";
  std::printf("figure: stale_stop_ms=%.0f (last command seen -> end of last walking period)\n",
              stop_ms);
  // The 300 ms target is a figure (deploy/bench.sh runs this test and reports it); the test
  // checks the behaviour with room for a loaded machine, so noise never fails it.
  EXPECT_LE(stop_ms, kBehaviourBound_ms) << "target 300 ms";
  const std::size_t before_thaw = r1.size();
  agents["r1"]->signal(SIGCONT);
  const auto thawed_at = Clock::now();
  EXPECT_TRUE(poll_until(3s,
                         [&] {
                           pump();
                           return r1.size() > before_thaw + 1 &&
                                  moved(r1[r1.size() - 2], r1.back());
                         }))
      << "r1 did not move again after its commands came back\n"
      << run.logs();
  std::printf("figure: moves_again_ms=%.0f\n", ms_between(thawed_at, r1.back().at));
}

// kill -9 of one agent mid-episode: its teammate notices within 300 ms and stops counting it;
// restarted, it has the team's state within 2 s and plays on.
TEST(Faults, AgentKilledIsNoticedAndRejoinsWhenRestarted) {
  SKIP_WITHOUT_NETNS();
  MultiHostRun run("test2_detections.yaml");
  Observer obs(run);
  auto server = run.discovery_server();
  auto agents = run.agents();
  auto sim = run.sim({"--clock", "realtime", "--episodes", "1000", "--seed", "4"});
  std::map<std::string, msg::AgentStatus> last;
  std::map<std::string, Clock::time_point> last_motion;
  auto pump = [&] {
    obs.statuses->take([&](const msg::AgentStatus& s) { last[s.robot_id()] = s; });
    obs.take_motion(last_motion);
  };
  auto knows = [&](const std::string& id, int n) {
    return last.count(id) && last[id].teammates_known() == n;
  };
  ASSERT_TRUE(poll_until(30s, [&] {
    pump();
    return knows("r1", 1) && knows("r2", 1) && last["r1"].tick() > 30;
  })) << run.logs();

  agents["r2"]->signal(SIGKILL);
  const auto killed_at = Clock::now();
  ASSERT_TRUE(poll_until(3s,
                         [&] {
                           pump();
                           return knows("r1", 0);
                         }))
      << "r1 never noticed r2 was gone\n"
      << run.logs();
  const double notice_ms = ms_between(killed_at, Clock::now());
  std::printf("figure: teammate_loss_noticed_ms=%.0f\n", notice_ms);
  EXPECT_LE(notice_ms, kBehaviourBound_ms) << "target 300 ms (a figure in deploy/bench.sh)";
  // ... and keeps it out of its world model while it is gone.
  bool came_back = false;
  poll_until(1s, [&] {
    pump();
    came_back = came_back || knows("r1", 1);
    return false;
  });
  EXPECT_FALSE(came_back) << "r1 counted the dead r2 again";

  agents["r2"]->wait_for(1s);
  const Robot r2 = run.robots()[1];
  ASSERT_EQ(r2.id, "r2");
  const auto restarted_at = Clock::now();
  auto again = run.agent(r2, "_restarted");
  last.erase("r2");
  Clock::time_point r2_knows{}, r1_knows{};
  const bool rejoined = poll_until(5s, [&] {
    pump();
    if (r2_knows == Clock::time_point{} && knows("r2", 1)) r2_knows = Clock::now();
    if (r1_knows == Clock::time_point{} && knows("r1", 1)) r1_knows = Clock::now();
    return r2_knows != Clock::time_point{} && r1_knows != Clock::time_point{};
  });
  ASSERT_TRUE(rejoined) << "r2 did not rejoin its team within 5 s\n" << run.logs();
  const double rejoin_ms = ms_between(restarted_at, std::max(r2_knows, r1_knows));
  std::printf("figure: rejoin_ms=%.0f (restart -> both teammates count each other)\n", rejoin_ms);
  // (rejoined within 5 s is asserted above; the 2 s target is a figure in deploy/bench.sh)
  // It plays on: it commands motion again.
  EXPECT_TRUE(poll_until(3s, [&] {
    pump();
    return last_motion.count("r2") && last_motion["r2"] > restarted_at;
  })) << run.logs();
}

// The sim bridge killed: no agent commands motion any more; a new sim bridge and play goes on.
TEST(Faults, SimBridgeKilledStopsEveryAgentAndPlayResumesWhenItReturns) {
  SKIP_WITHOUT_NETNS();
  MultiHostRun run("test2_detections.yaml");
  Observer obs(run);
  auto server = run.discovery_server();
  auto agents = run.agents();
  auto sim = run.sim({"--clock", "realtime", "--episodes", "1000", "--seed", "6"});
  std::map<std::string, Clock::time_point> last_motion;
  std::uint64_t truth_ticks = 0;
  auto pump = [&] {
    obs.truth->take([&](const msg::SimTruth&) { ++truth_ticks; });
    obs.take_motion(last_motion);
  };
  ASSERT_TRUE(poll_until(30s, [&] {
    pump();
    return last_motion.size() == 3 && truth_ticks > 30;
  })) << run.logs();
  sim->signal(SIGKILL);
  const auto killed_at = Clock::now();
  poll_until(2s, [&] {
    pump();
    return false;
  });
  for (const auto& [id, at] : last_motion) {
    // A command already under way when the sim died may still arrive; nothing after that.
    EXPECT_LT(ms_between(killed_at, at), 150.0) << id << " still commands motion";
  }
  const auto restarted_at = Clock::now();
  auto sim2 =
      run.sim({"--clock", "realtime", "--episodes", "1000", "--seed", "7"}, "sim_restarted.log");
  truth_ticks = 0;
  EXPECT_TRUE(poll_until(10s,
                         [&] {
                           pump();
                           bool all = truth_ticks > 20;
                           for (const auto& r : run.robots())
                             all = all && last_motion[r.id] > restarted_at;
                           return all;
                         }))
      << "play did not resume with the new sim bridge\n"
      << run.logs();
  std::printf("figure: play_resumed_ms=%.0f after the sim restarted\n",
              ms_between(restarted_at, Clock::now()));
}

// SIGINT and SIGTERM: every Tacit process (sim, agents, recorder, viewer) leaves cleanly, by its
// own code path, within 2 s.
TEST(Signals, EveryProcessExitsCleanlyWithinTwoSeconds) {
  const int domain = claim_domain(3);
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("tacit_sig_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::map<std::string, std::string> env = {{"TACIT_DOMAIN_ID", std::to_string(domain)},
                                                  {"TACIT_BUILD_DIR", build_dir()}};
  const std::string bin = build_dir() + "/bin/";
  const std::string scenario = deploy_dir() + "/scenarios/test2_realtime.yaml";
  const std::string agent_cfg = deploy_dir() + "/agents/test2_attacker.yaml";
  const std::string defender_cfg = deploy_dir() + "/agents/test2_defender.yaml";
  struct Proc {
    std::string name;
    int sig;
    std::string up;  // what its log says once it is up
    std::unique_ptr<ChildProcess> p;
  };
  std::vector<Proc> procs;
  auto add = [&](std::string name, int sig, std::string up, std::vector<std::string> argv) {
    procs.push_back({name, sig, std::move(up),
                     std::make_unique<ChildProcess>(argv, env, dir + "/" + name + ".log")});
  };
  // The agents' statuses say they are playing (one a tick answered).
  contract::Participant observer({.name = "test_observer", .domain_id = domain});
  auto statuses = observer.reader(topics::kAgentStatus);
  add("agent_r1", SIGTERM, "up: controller",
      {bin + "tacit-agent", "--robot", "r1", "--team", "blue", "--config", agent_cfg});
  add("agent_r2", SIGINT, "up: controller",
      {bin + "tacit-agent", "--robot", "r2", "--team", "blue", "--config", agent_cfg});
  add("agent_r3", SIGTERM, "up: controller",
      {bin + "tacit-agent", "--robot", "r3", "--team", "yellow", "--config", defender_cfg});
  add("teleop", SIGINT, "demonstrator training",
      {bin + "tacit-teleop", "--robot", "r1", "--behavior", "get_object", "--source",
       "demonstrator", "--log", dir + "/train.csv", "--duration-s", "600"});
  add("viewer", SIGTERM, "viewer on domain",
      {bin + "tacit-viewer", "--headless", "--record", dir + "/v.mp4"});
  add("sim", SIGINT, "scenario ",
      {bin + "tacit-sim", "--scenario", scenario, "--episodes", "1000"});
  // Everyone up and playing before the first signal. A fixed 6 s was not always enough under
  // heavy load (reproduced at nice 19 on a loaded machine: no agent had logged "up" after
  // 6 s, so agent_r1 got its signal while still starting and took more than 2 s to leave).
  // The 2 s bound is for a process that is running, so the clock starts once all are.
  std::set<std::string> playing;
  const bool all_up = poll_until(60s, [&] {
    statuses->take([&](const msg::AgentStatus& st) { playing.insert(st.robot_id()); });
    for (auto& pr : procs) {
      if (!pr.p->running()) return true;  // died early: reported below
      if (read_file(dir + "/" + pr.name + ".log").find(pr.up) == std::string::npos) return false;
    }
    return playing.size() == 3;
  });
  for (auto& pr : procs) {
    ASSERT_TRUE(pr.p->running()) << pr.name << " died early\n"
                                 << read_file(dir + "/" + pr.name + ".log");
  }
  ASSERT_TRUE(all_up) << "not everyone up and playing after 60 s (" << playing.size()
                      << " agents heard)";
  std::this_thread::sleep_for(1s);  // a second of play
  double worst_ms = 0;
  for (auto& pr : procs) {
    const auto sent = Clock::now();
    pr.p->signal(pr.sig);
    const auto code = pr.p->wait_for(2s);
    const double ms = ms_between(sent, Clock::now());
    worst_ms = std::max(worst_ms, ms);
    ASSERT_TRUE(code) << pr.name << " still running 2 s after signal " << pr.sig << "\n"
                      << read_file(dir + "/" + pr.name + ".log");
    EXPECT_FALSE(pr.p->killed_by_signal()) << pr.name << " died of the signal";
    EXPECT_TRUE(*code == 0 || *code == 130) << pr.name << " exit " << *code << "\n"
                                            << read_file(dir + "/" + pr.name + ".log");
    std::printf("figure: exit_ms %s=%.0f (signal %d, exit %d)\n", pr.name.c_str(), ms, pr.sig,
                *code);
  }
  std::printf("figure: exit_ms worst=%.0f\n", worst_ms);
}

}  // namespace
}  // namespace tacit::testing
