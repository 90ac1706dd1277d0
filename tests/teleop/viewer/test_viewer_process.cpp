// The tacit-viewer process: one clear line and exit 2 on bad flags, and a headless run
// beside a real lockstep game that writes snapshots and a video and leaves when the game
// is finished.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "../../integration/domain.hpp"
#include "../../integration/process.hpp"

namespace tacit::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct ViewerRun {
  int domain = claim_domain();
  fs::path dir = fresh_test_dir("tacit_viewer_it");
  std::map<std::string, std::string> env() const {
    return {{"TACIT_DOMAIN_ID", std::to_string(domain)}, {"TACIT_BUILD_DIR", build_dir()}};
  }
  std::unique_ptr<ChildProcess> viewer(std::vector<std::string> args,
                                       const std::string& log = "viewer.log") const {
    args.insert(args.begin(), build_dir() + "/bin/tacit-viewer");
    return std::make_unique<ChildProcess>(args, env(), (dir / log).string());
  }
  std::unique_ptr<ChildProcess> launch(std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv = {deploy_dir() + "/tacit", "launch",
                                     deploy_dir() + "/scenarios/smoke3.yaml"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(argv, env(), (dir / "launch.log").string());
  }
  std::string log(const std::string& name = "viewer.log") const {
    return read_file((dir / name).string());
  }
  // Waits until the viewer has its participant (so it sees the game from its start).
  bool wait_ready(ChildProcess& p) const {
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (std::chrono::steady_clock::now() < deadline && p.running()) {
      if (log().find("viewer on domain") != std::string::npos) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
};

std::vector<fs::path> pngs(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int count_frames(const fs::path& path) {
  cv::VideoCapture in(path.string());
  if (!in.isOpened()) return -1;
  int n = 0;
  cv::Mat f;
  while (in.read(f)) ++n;
  return n;
}

TEST(ViewerProcess, HelpExitsZero) {
  ViewerRun run;
  auto p = run.viewer({"--help"});
  const auto code = p->wait_for(10s);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0);
  const std::string out = run.log();
  for (const char* flag : {"--record", "--snapshots", "--snapshot-every-s", "--headless",
                           "--exit-on-finish", "--log-level"}) {
    EXPECT_NE(out.find(flag), std::string::npos) << flag << " missing from --help\n" << out;
  }
}

TEST(ViewerProcess, BadFlagsAreOneClearLineAndExitTwo) {
  ViewerRun run;
  const std::vector<std::vector<std::string>> cases = {
      {"--bogus"},
      {"--snapshot-every-s", "0"},
      {"--log-level", "loud"},
      {"--headless", "--record", "/nonexistent/tacit/out.mp4"},
      {"--camera", "R1!"},
      {"--camera", "r1", "--colour-table", "/nonexistent/colours.yaml"},
      {"--camera", "r1", "--colour-table", (run.dir / "no_pink.yaml").string()},
  };
  std::ofstream(run.dir / "no_pink.yaml") << "classes:\n  - {name: orange}\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string log = "bad" + std::to_string(i) + ".log";
    auto p = run.viewer(cases[i], log);
    const auto code = p->wait_for(10s);
    ASSERT_TRUE(code) << cases[i][0];
    EXPECT_EQ(*code, 2) << cases[i][0] << ": " << run.log(log);
    const std::string out = run.log(log);
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_EQ(out.rfind("tacit-viewer: ", 0), 0u) << out;
  }
}

// The smoke game (three robots, one lockstep episode): the viewer, started first, writes
// its snapshots and a video and leaves by itself with 0 when the sim says 'finished'.
TEST(ViewerProcess, HeadlessSnapshotsOfASmokeGameAndExitOnFinish) {
  ViewerRun run;
  const fs::path snaps = run.dir / "snapshots";
  const fs::path video = run.dir / "game.mp4";
  auto viewer = run.viewer({"--headless", "--snapshots", snaps.string(), "--exit-on-finish",
                            "--record", video.string(), "--log-level", "debug"});
  ASSERT_TRUE(run.wait_ready(*viewer)) << run.log();
  auto launch = run.launch();
  const auto launched = launch->wait_for(180s);
  ASSERT_TRUE(launched) << "launch did not finish\n" << run.log("launch.log");
  ASSERT_EQ(*launched, 0) << run.log("launch.log");
  const auto code = viewer->wait_for(15s);
  ASSERT_TRUE(code) << "the viewer did not leave after 'finished'\n" << run.log();
  EXPECT_EQ(*code, 0) << run.log();

  const auto files = pngs(snaps);
  ASSERT_GE(files.size(), 1u) << run.log();
  const bool has_end = std::any_of(files.begin(), files.end(), [](const fs::path& p) {
    return p.filename().string().find("_end.png") != std::string::npos;
  });
  EXPECT_TRUE(has_end) << "no snapshot of the episode's end\n" << run.log();
  const cv::Mat png = cv::imread(files.front().string());
  ASSERT_FALSE(png.empty()) << files.front();
  EXPECT_EQ(png.size(), cv::Size(1280, 680));
  EXPECT_EQ(files.front().filename().string().rfind("ep000_t", 0), 0u) << files.front();
  EXPECT_GT(count_frames(video), 0) << "the video was not finished\n" << run.log();
  // The agents send their particle clouds while a viewer listens.
  EXPECT_NE(run.log().find("particle cloud from r1"), std::string::npos) << run.log();
}

// Camera sensing end to end (test2.yaml: the sim renders each robot's camera, the agents
// perceive): the agents localise from the images, and the viewer's --camera panel writes
// snapshots of r1's image with its detections.
TEST(ViewerProcess, CameraPanelBesideACameraSensingGame) {
  ViewerRun run;
  const fs::path snaps = run.dir / "snapshots";
  auto viewer = run.viewer({"--headless", "--camera", "r1", "--snapshots", snaps.string(),
                            "--snapshot-every-s", "2", "--exit-on-finish"});
  ASSERT_TRUE(run.wait_ready(*viewer)) << run.log();
  const fs::path report = run.dir / "report.json";
  ChildProcess launch(
      {deploy_dir() + "/tacit", "launch", deploy_dir() + "/scenarios/test2.yaml", "--episodes", "1",
       "--seed", "3", "--score-localisation", "--report", report.string()},
      run.env(), (run.dir / "launch.log").string());
  const auto launched = launch.wait_for(180s);
  ASSERT_TRUE(launched) << run.log("launch.log");
  ASSERT_EQ(*launched, 0) << run.log("launch.log");
  const auto code = viewer->wait_for(15s);
  ASSERT_TRUE(code) << run.log();
  EXPECT_EQ(*code, 0) << run.log();

  const std::string json = read_file(report.string());
  const double error_cm = std::stod(json.substr(json.find("\"pose_error_cm_mean\": ") + 22));
  EXPECT_GT(error_cm, 0.0) << json;
  EXPECT_LT(error_cm, 30.0) << "the agents do not localise from their camera images";

  std::vector<fs::path> camera_pngs;
  for (const auto& p : pngs(snaps)) {
    if (p.filename().string().rfind("camera_r1_ep000_t", 0) == 0) camera_pngs.push_back(p);
  }
  ASSERT_GE(camera_pngs.size(), 2u) << run.log();
  const cv::Mat png = cv::imread(camera_pngs.front().string());
  EXPECT_EQ(png.size(), cv::Size(624, 504));
}

// Ctrl-C in the middle of a real-time game: the viewer leaves with 0 and its video is
// complete (readable to the end).
TEST(ViewerProcess, SigintFinishesTheVideo) {
  ViewerRun run;
  const fs::path video = run.dir / "game.mp4";
  auto viewer = run.viewer({"--headless", "--record", video.string()});
  ASSERT_TRUE(run.wait_ready(*viewer)) << run.log();
  auto launch = run.launch({"--clock", "realtime"});
  // The real-time game plays for a few seconds.
  std::this_thread::sleep_for(5s);
  ASSERT_TRUE(viewer->running()) << run.log();
  viewer->signal(SIGINT);
  const auto code = viewer->wait_for(5s);
  launch->signal(SIGINT);
  ASSERT_TRUE(code) << "the viewer did not stop within 5 s of SIGINT\n" << run.log();
  EXPECT_EQ(*code, 0) << run.log();
  EXPECT_GT(count_frames(video), 5) << run.log() << run.log("launch.log");
  launch->wait_for(10s);
}

}  // namespace
}  // namespace tacit::testing
