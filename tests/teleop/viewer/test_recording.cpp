// The viewer's outputs: a video paced by sim time that OpenCV can read back, snapshot
// timing and names, PNG files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tacit/viewer/recording.hpp"
#include "tacit/viewer/render.hpp"

namespace tacit::viewer {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("tacit_viewer_" + std::to_string(getpid()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int count_frames(const fs::path& path, cv::Size* size = nullptr) {
  cv::VideoCapture in(path.string());
  if (!in.isOpened()) return -1;
  int n = 0;
  cv::Mat f;
  while (in.read(f)) {
    if (size) *size = f.size();
    ++n;
  }
  return n;
}

Snapshot a_snapshot(double t) {
  Snapshot s;
  s.game.episode = 0;
  s.game.episode_time_s = t;
  s.ball = Vec2{t * 0.1, 0};
  s.robots.push_back({.id = "r1", .team = Team::kBlue, .truth = {-0.5, 0, 0}});
  return s;
}

// Debian's OpenCV 4.6 writes mp4v (MPEG-4 part 2) into .mp4 and MJPG into .avi through
// its FFmpeg backend; both read back frame for frame.
class VideoFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(VideoFormats, FramesFollowSimTimeAndReadBack) {
  const fs::path path = temp_dir() / (std::string("game") + GetParam());
  const Renderer renderer;
  VideoRecorder video;
  const auto err = video.open(path, renderer.frame_size());
  ASSERT_FALSE(err) << *err;
  int written = 0;
  for (int k = 0; k < 10; ++k) written += video.add(renderer.render(a_snapshot(0.1 * k)), 0.1 * k);
  EXPECT_EQ(written, 10);
  // 0.35 s later: the frames due at 1.0, 1.1 and 1.2 s, all of the newest picture.
  EXPECT_EQ(video.add(renderer.render(a_snapshot(1.25)), 1.25), 3);
  EXPECT_FALSE(video.wants(1.27));
  EXPECT_TRUE(video.wants(1.3));
  EXPECT_EQ(video.frames_written(), 13u);
  video.close();
  cv::Size size;
  EXPECT_EQ(count_frames(path, &size), 13);
  EXPECT_EQ(size, renderer.frame_size());
  cv::VideoCapture in(path.string());
  EXPECT_NEAR(in.get(cv::CAP_PROP_FPS), 10.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Codecs, VideoFormats, ::testing::Values(".mp4", ".avi"));

TEST(VideoRecorder, CodecFollowsTheExtension) {
  EXPECT_EQ(fourcc_name(fourcc_for("out.mp4")), "mp4v");
  EXPECT_EQ(fourcc_name(fourcc_for("OUT.AVI")), "MJPG");
  EXPECT_EQ(fourcc_name(fourcc_for("out")), "mp4v");
}

TEST(VideoRecorder, LongGapsAreNotFilledIn) {
  const fs::path path = temp_dir() / "gap.mp4";
  const Renderer renderer;
  VideoRecorder video;
  ASSERT_FALSE(video.open(path, renderer.frame_size(), {.fps = 10, .max_repeats = 5}));
  const cv::Mat f = renderer.render(a_snapshot(0));
  EXPECT_EQ(video.add(f, 0.0), 1);
  EXPECT_EQ(video.add(f, 60.0), 5);  // a paused sim: a minute is not 600 frames
  EXPECT_EQ(video.add(f, 60.1), 1);
  video.close();
  EXPECT_EQ(count_frames(path), 7);
}

TEST(VideoRecorder, WrongSizedFramesAreNotWritten) {
  const Renderer renderer;
  VideoRecorder video;
  ASSERT_FALSE(video.open(temp_dir() / "size.mp4", renderer.frame_size()));
  EXPECT_EQ(video.add(cv::Mat(10, 10, CV_8UC3), 0.0), 0);
}

TEST(VideoRecorder, MissingDirectoryIsAClearError) {
  VideoRecorder video;
  const auto err = video.open("/nonexistent/tacit/out.mp4", {1280, 680});
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("/nonexistent/tacit"), std::string::npos) << *err;
  EXPECT_FALSE(video.is_open());
}

TEST(SnapshotSchedule, FirstFrameThenEveryPeriodOfEachEpisode) {
  SnapshotSchedule schedule(1.0);
  std::vector<double> due;
  for (int k = 1; k <= 30; ++k) {
    if (schedule.due(0, 0.1 * k)) due.push_back(0.1 * k);
  }
  ASSERT_EQ(due.size(), 4u);
  EXPECT_NEAR(due[0], 0.1, 1e-9);
  EXPECT_NEAR(due[1], 1.0, 1e-9);
  EXPECT_NEAR(due[2], 2.0, 1e-9);
  EXPECT_NEAR(due[3], 3.0, 1e-9);
  EXPECT_TRUE(schedule.due(1, 0.1));  // a new episode starts over
  EXPECT_FALSE(schedule.due(1, 0.2));
  // Frames that skip a period catch up on the next multiple, once.
  EXPECT_TRUE(schedule.due(1, 2.35));
  EXPECT_FALSE(schedule.due(1, 2.9));
  EXPECT_TRUE(schedule.due(1, 3.05));
}

TEST(SnapshotName, EpisodeAndEpisodeTime) {
  EXPECT_EQ(snapshot_name(3, 12.4), "ep003_t012.4.png");
  EXPECT_EQ(snapshot_name(3, 12.44), "ep003_t012.4.png");
  EXPECT_EQ(snapshot_name(12, 0.1, true), "ep012_t000.1_end.png");
}

TEST(Png, WrittenAndReadBackUnchanged) {
  const fs::path path = temp_dir() / snapshot_name(0, 1.0);
  const Renderer renderer;
  const cv::Mat frame = renderer.render(a_snapshot(1.0));
  ASSERT_FALSE(write_png(path, frame));
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), frame.size());
  EXPECT_EQ(cv::norm(back, frame, cv::NORM_INF), 0.0);  // PNG is lossless
  EXPECT_TRUE(write_png("/nonexistent/tacit/x.png", frame));
}

}  // namespace
}  // namespace tacit::viewer
