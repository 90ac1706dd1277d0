#include "tacit/viewer/recording.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <system_error>

namespace tacit::viewer {

int fourcc_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                       : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
}

std::string fourcc_name(int fourcc) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i)
    s[static_cast<std::size_t>(i)] = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
  return s;
}

std::optional<std::string> VideoRecorder::open(const std::filesystem::path& path,
                                               cv::Size frame_size, Options options) {
  close();
  const auto dir = path.parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
    return "directory " + dir.string() + " does not exist";
  }
  if (!(options.fps > 0)) return "the frame rate must be positive";
  const int fourcc = fourcc_for(path);
  try {
    writer_.open(path.string(), fourcc, options.fps, frame_size, true);
  } catch (const cv::Exception& e) {
    return "OpenCV cannot write " + fourcc_name(fourcc) + " video: " + e.what();
  }
  if (!writer_.isOpened()) {
    return "OpenCV's video backends cannot write " + fourcc_name(fourcc) + " to this file" +
           " (try .avi for MJPG)";
  }
  size_ = frame_size;
  options_ = options;
  next_due_s_.reset();
  frames_ = 0;
  return std::nullopt;
}

bool VideoRecorder::wants(double sim_time_s) const {
  return is_open() && (!next_due_s_ || sim_time_s >= *next_due_s_ - 1e-6);
}

int VideoRecorder::add(const cv::Mat& frame, double sim_time_s) {
  if (!is_open() || frame.size() != size_ || frame.type() != CV_8UC3) return 0;
  const double period = 1.0 / options_.fps;
  if (!next_due_s_) next_due_s_ = sim_time_s;
  // A clock that went back (a new sim on the same domain) restarts the pacing.
  if (sim_time_s < *next_due_s_ - 2 * period) next_due_s_ = sim_time_s;
  int written = 0;
  while (sim_time_s >= *next_due_s_ - 1e-6) {
    if (written < options_.max_repeats) {
      writer_.write(frame);
      ++written;
    }
    *next_due_s_ += period;
  }
  frames_ += static_cast<std::uint64_t>(written);
  return written;
}

void VideoRecorder::close() {
  if (writer_.isOpened()) writer_.release();
}

bool SnapshotSchedule::due(std::uint32_t episode, double episode_time_s) {
  if (episode_ != episode) {
    episode_ = episode;
    next_due_s_ = episode_time_s;
  }
  if (episode_time_s + 1e-6 < next_due_s_) return false;
  // The next snapshot at the next multiple of the period (frames may skip some).
  next_due_s_ = (std::floor(episode_time_s / every_s_ + 1e-6) + 1) * every_s_;
  return true;
}

std::string snapshot_name(std::uint32_t episode, double episode_time_s, bool end) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "ep%03u_t%05.1f%s.png", episode,
                std::max(0.0, episode_time_s), end ? "_end" : "");
  return buf.data();
}

std::optional<std::string> write_png(const std::filesystem::path& path, const cv::Mat& frame) {
  try {
    if (cv::imwrite(path.string(), frame)) return std::nullopt;
  } catch (const cv::Exception& e) {
    return "cannot write " + path.string() + ": " + e.what();
  }
  return "cannot write " + path.string();
}

}  // namespace tacit::viewer
