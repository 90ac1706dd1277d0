// tacit-viewer: watches the game. Subscribes to the sim's truth and game state and to every
// agent's pose estimate and status, turns them into a snapshot for tacit_viewer_render,
// and shows it (a window where a display exists), records it (a video paced by sim time)
// and writes PNG snapshots. It only listens: it never slows a lockstep run down.

#include <netdb.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/highgui.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "tacit/config.hpp"
#include "tacit/contract/cli.hpp"
#include "tacit/contract/dds.hpp"
#include "tacit/contract/shell.hpp"
#include "tacit/viewer/camera_view.hpp"
#include "tacit/viewer/recording.hpp"
#include "tacit/viewer/render.hpp"

namespace {

using namespace tacit;
namespace msg = tacit::msg;
namespace topics = tacit::contract::topics;
namespace fs = std::filesystem;

constexpr double kStaleAfter_s = 1.0;  // sim seconds after which an estimate is not drawn
constexpr const char* kWindow = "tacit-viewer";

const char* phase_name(std::uint8_t phase) {
  switch (phase) {
    case msg::PHASE_WAITING:
      return "waiting";
    case msg::PHASE_RUNNING:
      return "running";
    case msg::PHASE_GOAL:
      return "goal";
    case msg::PHASE_TIMEOUT:
      return "timeout";
    case msg::PHASE_FINISHED:
      return "finished";
    default:
      return "?";
  }
}

// Whether an X server answers at `display` ("[host]:N[.screen]"). Debian's OpenCV draws
// windows with Qt, which aborts the process when it cannot reach the display, so a stale
// DISPLAY (an old ssh or tmux session) must be caught before the first window.
bool display_reachable(const std::string& display) {
  const auto colon = display.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = display.substr(0, colon);
  const int number = std::atoi(display.c_str() + colon + 1);
  int fd = -1;
  if (host.empty() || host == "unix") {
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "/tmp/.X11-unix/X%d", number);
    fd = socket(AF_UNIX, SOCK_STREAM, 0);
    const bool ok =
        fd >= 0 && connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
    if (fd >= 0) close(fd);
    return ok;
  }
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(6000 + number).c_str(), &hints, &found) != 0) {
    return false;
  }
  bool ok = false;
  for (addrinfo* a = found; a && !ok; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    ok = fd >= 0 && connect(fd, a->ai_addr, a->ai_addrlen) == 0;
    if (fd >= 0) close(fd);
  }
  freeaddrinfo(found);
  return ok;
}

viewer::StatusView to_view(const msg::AgentStatus& s) {
  viewer::StatusView v;
  v.mode = s.mode().to_string();
  v.controller = s.controller().to_string();
  for (const auto& b : s.behaviors()) {
    v.behaviors.push_back({b.name().to_string(), b.bound_object().to_string(), b.weight(),
                           b.case_id(), b.case_distance()});
  }
  v.forward = s.forward();
  v.strafe = s.strafe();
  v.turn = s.turn();
  v.action = s.action();
  return v;
}

// The latest of every topic, and the episode bookkeeping the outputs need.
class GameModel {
 public:
  // The last few samples of each robot, so a truth sample can be drawn with the estimate
  // and the status of its own tick.
  struct Agent {
    std::deque<msg::PoseEstimate> poses;
    std::deque<msg::AgentStatus> statuses;
    std::optional<msg::ParticleCloud> particles;
  };

  void on_pose(const msg::PoseEstimate& p) { keep(agents_[p.robot_id()].poses, p); }
  void on_status(const msg::AgentStatus& s) { keep(agents_[s.robot_id()].statuses, s); }
  void on_particles(const msg::ParticleCloud& c) {
    auto& slot = agents_[c.robot_id()].particles;
    if (!slot) spdlog::debug("particle cloud from {} ({} particles)", c.robot_id(), c.x().size());
    slot = c;
  }
  void on_game(const msg::GameState& g) { game_ = g; }

  // Returns the episode that this truth sample ended, if it starts another one.
  std::optional<std::uint32_t> on_truth(const msg::SimTruth& t) {
    std::optional<std::uint32_t> ended;
    const bool new_episode =
        !truth_ || truth_->episode() != t.episode() || t.stamp() + 0.5 < truth_->stamp();
    if (truth_) {
      const double dt = t.stamp() - truth_->stamp();
      if (dt > 1e-6 && dt < 1.0) tick_s_ = dt;
      if (new_episode && truth_->episode() != msg::WARM_UP_EPISODE) ended = truth_->episode();
    }
    // The first truth of an episode is sent after its first tick.
    if (new_episode) episode_start_s_ = t.stamp() - tick_s_;
    truth_ = t;
    return ended;
  }

  // The episode being played (none during the warm-up or before any truth).
  std::optional<std::uint32_t> episode() const {
    if (!truth_ || truth_->episode() == msg::WARM_UP_EPISODE) return std::nullopt;
    return truth_->episode();
  }
  double sim_time_s() const { return truth_ ? truth_->stamp() : 0.0; }
  double episode_time_s() const { return truth_ ? truth_->stamp() - episode_start_s_ : 0.0; }

  viewer::Snapshot snapshot() const {
    viewer::Snapshot s;
    s.game.episode = episode();
    s.game.episode_time_s = episode_time_s();
    s.game.sim_time_s = sim_time_s();
    if (!episode()) s.game.phase = truth_ ? "warm-up" : "waiting for the sim";
    if (game_) {
      s.game.score_blue = static_cast<int>(game_->score_blue());
      s.game.score_yellow = static_cast<int>(game_->score_yellow());
      // The game state speaks of the episode being played only once it has caught up.
      if (episode() && game_->episode() == *episode()) {
        s.game.phase = phase_name(game_->phase());
        s.game.last_event = game_->last_event().to_string();
      }
    }
    if (!truth_) return s;
    s.ball = Vec2{truth_->ball().x(), truth_->ball().y()};
    for (const auto& rt : truth_->robots()) {
      viewer::RobotView r;
      r.id = rt.robot_id().to_string();
      r.team = rt.team() == msg::TEAM_YELLOW ? Team::kYellow : Team::kBlue;
      r.truth = {rt.pose().x(), rt.pose().y(), rt.pose().theta()};
      r.holding_ball = rt.holding_ball();
      const auto it = agents_.find(r.id);
      if (it != agents_.end()) {
        const Agent& a = it->second;
        const auto* pose = nearest(a.poses, truth_->stamp());
        if (pose && std::abs(pose->stamp() - truth_->stamp()) < kStaleAfter_s) {
          const auto& p = pose->pose();
          r.estimate = Pose2{p.x(), p.y(), p.theta()};
          r.cov_xx = pose->covariance()[0];
          r.cov_xy = pose->covariance()[1];
          r.cov_yy = pose->covariance()[4];
        }
        if (a.particles && std::abs(a.particles->stamp() - truth_->stamp()) < kStaleAfter_s) {
          for (std::size_t i = 0; i < a.particles->x().size(); ++i) {
            r.particles.push_back({a.particles->x()[i], a.particles->y()[i]});
          }
        }
        if (const auto* status = nearest(a.statuses, truth_->stamp())) {
          r.status_lines = viewer::format_status(to_view(*status));
          if (std::abs(status->stamp() - truth_->stamp()) >= kStaleAfter_s) {
            r.status_lines.front() += "  [stale]";
          }
        }
      }
      if (r.status_lines.empty()) r.status_lines.push_back("no status yet");
      s.robots.push_back(std::move(r));
    }
    return s;
  }

 private:
  template <typename Msg>
  static void keep(std::deque<Msg>& history, const Msg& sample) {
    history.push_back(sample);
    if (history.size() > 8) history.pop_front();
  }
  // The sample whose stamp is closest to `stamp` (the later one on a tie).
  template <typename Msg>
  static const Msg* nearest(const std::deque<Msg>& history, double stamp) {
    const Msg* best = nullptr;
    for (const auto& m : history) {
      if (!best || std::abs(m.stamp() - stamp) <= std::abs(best->stamp() - stamp)) best = &m;
    }
    return best;
  }

  std::map<std::string, Agent> agents_;
  std::optional<msg::SimTruth> truth_;
  std::optional<msg::GameState> game_;
  double tick_s_ = 0.1;
  double episode_start_s_ = 0;
};

struct Options {
  std::string record;
  std::string snapshots;
  double snapshot_every_s = 1.0;
  bool headless = false;
  bool exit_on_finish = false;
  std::string log_level = "info";
  std::string camera;  // a robot id: show its camera image with its detections
  std::string colour_table = perception::ColourTable::shipped();
};

// --camera <id>: the robot's camera image (sensing: camera) with what perception makes of
// it, in a second window and as camera_<id>_*.png snapshots every --snapshot-every-s.
class CameraPanel {
 public:
  CameraPanel(const Options& o, bool window)
      : robot_(o.camera),
        window_name_("tacit-viewer camera " + o.camera),
        snapshots_(o.snapshots),
        schedule_(o.snapshot_every_s),
        window_(window),
        detector_(FieldModel::standard(), CameraModel::ers7(),
                  perception::ColourTable::load_file(o.colour_table)) {}

  void attach(contract::Participant& participant, contract::DataWaiter& waiter) {
    reader_ = participant.reader(topics::kSensing, robot_);
    waiter.attach(*reader_);
    if (window_) cv::namedWindow(window_name_, cv::WINDOW_AUTOSIZE);
  }

  void poll() {
    std::optional<msg::RobotSensing> newest;
    reader_->take([&](const msg::RobotSensing& s) {
      if (s.robot_id() == robot_ && s.image().width() > 0) newest = s;
    });
    if (!newest) return;
    const auto& im = newest->image();
    const cv::Mat bgr(im.height(), im.width(), CV_8UC3,
                      const_cast<std::uint8_t*>(im.data().data()));
    detector_.detect(bgr, newest->head_pan(), detections_);
    if (newest->episode() != episode_) {
      episode_ = newest->episode();
      episode_start_s_ = newest->stamp();
    }
    const double t = newest->stamp() - episode_start_s_;
    char header[128];
    std::snprintf(header, sizeof header, "%s camera  episode %s  t %.1f s  pan %.0f deg  %zu seen",
                  robot_.c_str(),
                  episode_ == msg::WARM_UP_EPISODE ? "warm-up" : std::to_string(episode_).c_str(),
                  t, newest->head_pan() * 180.0 / kPi, detections_.sightings.size());
    viewer::draw_camera_view(bgr, detections_, field_, header, frame_);
    if (window_) cv::imshow(window_name_, frame_);
    if (!snapshots_.empty() && episode_ != msg::WARM_UP_EPISODE && schedule_.due(episode_, t)) {
      const fs::path path =
          fs::path(snapshots_) / ("camera_" + robot_ + "_" + viewer::snapshot_name(episode_, t));
      if (auto err = viewer::write_png(path, frame_)) {
        spdlog::error("camera snapshot: {}", *err);
      } else {
        ++written_;
      }
    }
  }
  int snapshots() const { return written_; }

 private:
  std::string robot_, window_name_, snapshots_;
  viewer::SnapshotSchedule schedule_;
  bool window_;
  FieldModel field_ = FieldModel::standard();
  perception::Detector detector_;
  perception::Detections detections_;
  std::unique_ptr<contract::Reader<msg::RobotSensing>> reader_;
  std::uint32_t episode_ = msg::WARM_UP_EPISODE;
  double episode_start_s_ = 0;
  cv::Mat frame_;
  int written_ = 0;
};

// Renders and writes the video and PNG frames on a thread of its own, in the order the
// truth arrived, so taking samples never waits for an encoder: a lockstep sim runs far
// faster than real time and the readers keep only the last few samples.
class OutputWorker {
 public:
  struct Job {
    viewer::Snapshot snapshot;
    double sim_time_s = 0;
    bool video = false;
    std::string png;  // file name in the snapshot directory, or empty
  };

  OutputWorker(const viewer::Renderer& renderer, viewer::VideoRecorder& recorder,
               fs::path snapshot_dir)
      : renderer_(renderer), recorder_(recorder), dir_(std::move(snapshot_dir)) {
    thread_ = std::thread([this] { loop(); });
  }
  ~OutputWorker() { finish(); }
  OutputWorker(const OutputWorker&) = delete;
  OutputWorker& operator=(const OutputWorker&) = delete;

  void push(Job job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (jobs_.size() >= kCapacity) {
        // Fallen far behind: drop a frame that is only video (the video repeats the next).
        const auto it =
            std::find_if(jobs_.begin(), jobs_.end(), [](const Job& j) { return j.png.empty(); });
        if (it == jobs_.end()) return;
        jobs_.erase(it);
        ++dropped_;
      }
      jobs_.push_back(std::move(job));
    }
    cv_.notify_one();
  }
  // Writes what is queued, then stops.
  void finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_one();
    if (thread_.joinable()) thread_.join();
  }
  int snapshots() const { return snapshots_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  static constexpr std::size_t kCapacity = 2000;  // about 3 minutes of game at 10 Hz

  void loop() {
    cv::Mat frame;
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] { return done_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // done and drained
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      renderer_.render(job.snapshot, frame);
      if (job.video) recorder_.add(frame, job.sim_time_s);
      if (!job.png.empty()) save(job.png, frame);
    }
  }

  void save(const std::string& name, const cv::Mat& frame) {
    const fs::path path = dir_ / name;
    if (auto err = viewer::write_png(path, frame)) {
      if (!png_failed_) spdlog::error("snapshot: {}", *err);
      png_failed_ = true;
      return;
    }
    ++snapshots_;
    spdlog::debug("snapshot {}", path.string());
  }

  const viewer::Renderer& renderer_;
  viewer::VideoRecorder& recorder_;
  fs::path dir_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  bool done_ = false;
  std::uint64_t dropped_ = 0;
  int snapshots_ = 0;
  bool png_failed_ = false;
  std::thread thread_;
};

class ViewerApp {
 public:
  ViewerApp(const Options& o, bool window)
      : options_(o), window_(window), schedule_(o.snapshot_every_s) {}

  // Returns an error message for a bad output option.
  std::optional<std::string> open_outputs() {
    if (!options_.snapshots.empty()) {
      std::error_code ec;
      fs::create_directories(options_.snapshots, ec);
      if (ec || !fs::is_directory(options_.snapshots)) {
        return "--snapshots " + options_.snapshots + ": cannot create the directory";
      }
    }
    if (!options_.record.empty()) {
      if (auto err = recorder_.open(options_.record, renderer_.frame_size())) {
        return "--record " + options_.record + ": " + *err;
      }
      spdlog::info("recording {} ({}x{}, {} at 10 fps of sim time)", options_.record,
                   renderer_.frame_size().width, renderer_.frame_size().height,
                   viewer::fourcc_name(viewer::fourcc_for(options_.record)));
    }
    if (window_) {
      try {
        cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);
      } catch (const cv::Exception& e) {
        spdlog::warn("no window ({}); going on headless", e.what());
        window_ = false;
      }
    }
    return std::nullopt;
  }

  bool has_window() const { return window_; }

  // Until shutdown, 'q' in the window, or the game's end with --exit-on-finish.
  void run(contract::Participant& participant) {
    auto truth_in = participant.reader(topics::kSimTruth);
    auto pose_in = participant.reader(topics::kTeamPose);
    auto status_in = participant.reader(topics::kAgentStatus);
    auto particles_in = participant.reader(topics::kParticles);
    auto game_in = participant.reader(topics::kGameState);
    contract::DataWaiter waiter;
    waiter.attach(*truth_in);
    waiter.attach(*pose_in);
    waiter.attach(*status_in);
    waiter.attach(*game_in);
    OutputWorker outputs(renderer_, recorder_, options_.snapshots);
    outputs_ = &outputs;
    std::optional<CameraPanel> camera;
    if (!options_.camera.empty()) {
      camera.emplace(options_, window_);
      camera->attach(participant, waiter);
    }

    bool finished = false;
    bool game_seen = false;  // a game state writer (the sim) has been matched
    auto game_lost_at = std::chrono::steady_clock::now();  // last seen matched
    auto next_show = std::chrono::steady_clock::now();
    while (!contract::shutdown_requested()) {
      waiter.wait(std::chrono::milliseconds(window_ ? 15 : 100));
      pose_in->take([&](const msg::PoseEstimate& p) { model_.on_pose(p); });
      status_in->take([&](const msg::AgentStatus& s) { model_.on_status(s); });
      particles_in->take([&](const msg::ParticleCloud& c) { model_.on_particles(c); });
      truth_in->take([&](const msg::SimTruth& t) {
        spdlog::trace("truth tick {} stamp {:.1f} episode {}", t.tick(), t.stamp(), t.episode());
        // Truth of tick k goes out before the agents answer tick k's sensing: it is drawn
        // when the next one arrives, with the estimates of its own tick.
        flush_truth();
        pending_truth_ = t;
      });
      if (camera) camera->poll();
      game_in->take([&](const msg::GameState& g) {
        flush_truth();  // the referee speaks after the episode's last tick
        spdlog::debug("game state: episode {} phase {} '{}'", g.episode(), phase_name(g.phase()),
                      g.last_event().to_string());
        model_.on_game(g);
        if (g.phase() == msg::PHASE_GOAL || g.phase() == msg::PHASE_TIMEOUT ||
            g.phase() == msg::PHASE_FINISHED) {
          end_episode(g.episode(), g);
        }
        if (g.phase() == msg::PHASE_FINISHED) {
          finished = true;
          spdlog::info("game finished: blue {} : {} yellow", g.score_blue(), g.score_yellow());
        }
      });
      // The window shows the newest state at most 30 times a second of wall time.
      if (window_ && std::chrono::steady_clock::now() >= next_show) {
        next_show = std::chrono::steady_clock::now() + std::chrono::milliseconds(33);
        renderer_.render(model_.snapshot(), window_frame_);
        cv::imshow(kWindow, window_frame_);
      }
      if (window_) {
        const int key = cv::waitKey(1);
        if (key == 'q' || key == 27) break;
        if (cv::getWindowProperty(kWindow, cv::WND_PROP_VISIBLE) < 1) break;  // closed
      }
      if (finished && options_.exit_on_finish) break;
      // A sim that went away without our seeing 'finished' (a sample still in flight is
      // dropped with its writer) has finished as far as we can tell.
      if (options_.exit_on_finish) {
        const int writers = game_in->matched();
        const auto now = std::chrono::steady_clock::now();
        if (writers > 0) {
          game_seen = true;
          game_lost_at = now;
        } else if (game_seen && now - game_lost_at > std::chrono::seconds(1)) {
          spdlog::warn("the sim left without a 'finished' game state; leaving");
          break;
        }
      }
    }
    flush_truth();
    if (window_) cv::destroyAllWindows();
    outputs.finish();
    outputs_ = nullptr;
    recorder_.close();
    spdlog::info(
        "viewer: {} video frame(s), {} snapshot(s), {} camera snapshot(s), {} frame(s) dropped "
        "behind, {} invalid sample(s)",
        recorder_.frames_written(), outputs.snapshots(), camera ? camera->snapshots() : 0,
        outputs.dropped(),
        truth_in->rejected() + pose_in->rejected() + status_in->rejected() + game_in->rejected() +
            particles_in->rejected());
  }

 private:
  void flush_truth() {
    if (!pending_truth_) return;
    if (pending_truth_->stamp() + 0.5 < model_.sim_time_s()) {
      // The clock went back: a new sim on this domain, whose episodes count from 0 again.
      spdlog::info("a new game started");
      ended_.clear();
      schedule_ = viewer::SnapshotSchedule(options_.snapshot_every_s);
      last_of_episode_.reset();
    }
    if (const auto ended = model_.on_truth(*pending_truth_)) end_episode(*ended, std::nullopt);
    pending_truth_.reset();
    on_truth();
  }

  // A new truth sample: queue it for every output that wants this frame.
  void on_truth() {
    const auto episode = model_.episode();
    if (!episode) return;  // the warm-up is only shown, never recorded
    OutputWorker::Job job;
    job.snapshot = model_.snapshot();
    job.sim_time_s = model_.sim_time_s();
    job.video = recorder_.is_open();
    if (!options_.snapshots.empty() && schedule_.due(*episode, model_.episode_time_s())) {
      job.png = viewer::snapshot_name(*episode, model_.episode_time_s());
    }
    last_of_episode_ = job.snapshot;
    last_episode_ = *episode;
    if (job.video || !job.png.empty()) outputs_->push(std::move(job));
  }

  // One snapshot of the episode's last frame, with the referee's verdict when known.
  void end_episode(std::uint32_t episode, const std::optional<msg::GameState>& game) {
    if (episode == msg::WARM_UP_EPISODE || ended_.count(episode)) return;
    if (!last_of_episode_ || last_episode_ != episode) return;
    ended_.insert(episode);
    OutputWorker::Job job;
    job.snapshot = *last_of_episode_;
    auto& g = job.snapshot.game;
    if (game) {
      g.phase = phase_name(game->phase());
      g.last_event = game->last_event().to_string();
      g.score_blue = static_cast<int>(game->score_blue());
      g.score_yellow = static_cast<int>(game->score_yellow());
      g.episode_time_s = game->episode_time();
    } else {
      g.phase = "ended";
    }
    spdlog::info("episode {} ended after {:.1f} s: {}", episode, g.episode_time_s,
                 g.last_event.empty() ? g.phase : g.last_event);
    if (options_.snapshots.empty()) return;
    job.png = viewer::snapshot_name(episode, g.episode_time_s, /*end=*/true);
    outputs_->push(std::move(job));
  }

  Options options_;
  bool window_;
  viewer::Renderer renderer_;
  viewer::VideoRecorder recorder_;
  viewer::SnapshotSchedule schedule_;
  GameModel model_;
  OutputWorker* outputs_ = nullptr;
  std::optional<msg::SimTruth> pending_truth_;
  cv::Mat window_frame_;
  std::optional<viewer::Snapshot> last_of_episode_;
  std::uint32_t last_episode_ = msg::WARM_UP_EPISODE;
  std::set<std::uint32_t> ended_;
};

}  // namespace

int main(int argc, char** argv) {
  tacit::contract::install_shutdown_handler();
  CLI::App app{
      "tacit-viewer: top-down view of the game (truth, estimates, behaviours); a window where a "
      "display exists, video and PNG snapshots anywhere"};
  Options o;
  app.add_option("--record", o.record,
                 "record a video here, 10 fps of sim time (.mp4: mp4v; .avi: MJPG)");
  app.add_option("--snapshots", o.snapshots,
                 "write PNG frames into this directory (every --snapshot-every-s and at each "
                 "episode's end)");
  app.add_option("--snapshot-every-s", o.snapshot_every_s, "sim seconds between snapshots")
      ->check(CLI::PositiveNumber);
  app.add_flag("--headless", o.headless, "no window, even if DISPLAY is set");
  app.add_flag("--exit-on-finish", o.exit_on_finish,
               "leave when the game state says the game is finished");
  app.add_option("--camera", o.camera,
                 "also show this robot's camera image with its detections (sensing: camera)");
  app.add_option("--colour-table", o.colour_table, "colour table YAML for --camera");
  tacit::contract::cli::add_log_level(app, o.log_level);
  if (auto status = tacit::contract::cli::parse(app, argc, argv, "tacit-viewer")) return *status;
  if (!o.camera.empty() && !tacit::contract::valid_robot_id(o.camera)) {
    fmt::print(stderr, "tacit-viewer: --camera '{}': must match [a-z0-9_]{{1,16}}\n", o.camera);
    return tacit::kExitBadInput;
  }
  if (!o.camera.empty()) {
    try {
      // Bad input (the table, or a colour the field needs missing from it): before anything.
      const tacit::perception::Detector check(
          tacit::FieldModel::standard(), tacit::CameraModel::ers7(),
          tacit::perception::ColourTable::load_file(o.colour_table));
    } catch (const tacit::ConfigError& e) {
      fmt::print(stderr, "tacit-viewer: {}\n", e.what());
      return tacit::kExitBadInput;
    }
  }
  tacit::contract::shell::start_logging(o.log_level, "viewer");
  // OpenCV reports its own failures through return values we check; keep stderr to ours.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);

  const char* display = std::getenv("DISPLAY");
  bool window = !o.headless && display && *display;
  if (window && !display_reachable(display)) {
    spdlog::warn("DISPLAY={} does not answer; going on headless", display);
    window = false;
  }
  return tacit::contract::shell::run_reporting_errors("tacit-viewer", [&] {
    ViewerApp viewer(o, window);
    if (auto err = viewer.open_outputs()) {
      fmt::print(stderr, "tacit-viewer: {}\n", *err);
      return tacit::kExitBadInput;
    }
    tacit::contract::Participant participant({.name = "tacit_viewer"});
    spdlog::info("viewer on domain {}: {}{}{}", participant.domain_id(),
                 viewer.has_window() ? "window" : "headless", o.record.empty() ? "" : ", recording",
                 o.snapshots.empty() ? "" : ", snapshots in " + o.snapshots);
    viewer.run(participant);
    return 0;
  });
}
