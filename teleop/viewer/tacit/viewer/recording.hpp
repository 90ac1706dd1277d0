#pragma once
// Where rendered frames go besides the window: a video paced by sim time, and PNG
// snapshots every N sim seconds of an episode plus one at each episode's end. DDS-free.

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>

namespace tacit::viewer {

// The codec for a recording path: MJPG for ".avi", mp4v (MPEG-4 part 2) otherwise.
// Debian's OpenCV 4.6 writes both through its FFmpeg backend.
int fourcc_for(const std::filesystem::path& path);
std::string fourcc_name(int fourcc);

// A video whose frames follow sim time, not wall time: one frame per 1/fps sim seconds.
// When frames arrive further apart (a lockstep sim that runs faster than the viewer
// renders), the newest frame is repeated so the video keeps the game's pace.
class VideoRecorder {
 public:
  struct Options {
    double fps = 10;
    int max_repeats = 50;  // a longer gap (a paused sim) is not filled in
  };
  VideoRecorder() = default;
  ~VideoRecorder() { close(); }
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Opens the file; returns why not (the directory, or a backend that cannot write it).
  std::optional<std::string> open(const std::filesystem::path& path, cv::Size frame_size,
                                  Options options);
  std::optional<std::string> open(const std::filesystem::path& path, cv::Size frame_size) {
    return open(path, frame_size, Options{});
  }
  bool is_open() const { return writer_.isOpened(); }
  // Whether a frame stamped `sim_time_s` would be written (so callers render only then).
  bool wants(double sim_time_s) const;
  // Writes `frame` as many times as sim time has advanced by frame periods; returns how
  // many frames were written.
  int add(const cv::Mat& frame, double sim_time_s);
  std::uint64_t frames_written() const { return frames_; }
  // Finishes the file (the MP4 index is written here).
  void close();

 private:
  cv::VideoWriter writer_;
  cv::Size size_;
  Options options_;
  std::optional<double> next_due_s_;
  std::uint64_t frames_ = 0;
};

// Snapshot times within one episode: the first frame, then every `every_s` sim seconds.
class SnapshotSchedule {
 public:
  explicit SnapshotSchedule(double every_s) : every_s_(every_s) {}
  // True once per period; call with every frame of the episode, in order.
  bool due(std::uint32_t episode, double episode_time_s);

 private:
  double every_s_;
  std::optional<std::uint32_t> episode_;
  double next_due_s_ = 0;
};

// "ep003_t012.4.png"; "ep003_t012.4_end.png" for the frame that ends an episode.
std::string snapshot_name(std::uint32_t episode, double episode_time_s, bool end = false);

// Writes a PNG; returns an error message on failure.
std::optional<std::string> write_png(const std::filesystem::path& path, const cv::Mat& frame);

}  // namespace tacit::viewer
