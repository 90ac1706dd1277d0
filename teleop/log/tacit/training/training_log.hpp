#pragma once
// The training log: what a robot perceived and what its trainer commanded, every control
// period (sec. III-D), as plain text a person can read. Written append-only, one record
// per write(2), so `kill -9` of the recorder loses at most the record being written; a
// torn last line is detected and skipped on read. SI units (m, rad, s), like the wire:
// the case-base builder converts to the paper's units, in one place (tacit/units.hpp via
// the CBR library's behaviour inputs).
//
// File layout (CSV with '#' header lines):
//   # tacit training log v1
//   # robot: r2
//   # behavior: get_object
//   # bindings: object=ball            (space-separated name=value pairs)
//   # source: demonstrator seed=3      (free text: who trained)
//   # units: m, rad, s; axes in [-1, 1]; action 0 none, 1 kick, 2 pass
//   seq,stamp_s,episode,robot_x_m,...   (the column line, kColumns below, exactly)
//   1,0.100,0,...                       (one record per line)

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tacit/geometry.hpp"

namespace tacit::training {

// An object of the robot's world model, in the field frame.
struct ObjectState {
  bool valid = false;  // known to the world model at this time
  double x_m = 0;
  double y_m = 0;
};

struct TrainingRecord {
  std::uint64_t seq = 0;  // recorder's record number, from 1
  double stamp_s = 0;     // sim (or robot) clock
  std::uint32_t episode = 0;
  Pose2 robot;  // the robot's own estimate (x_m, y_m, theta rad)
  double position_sigma_m = 0;
  bool holding_ball = false;
  ObjectState ball;
  double ball_age_s = 0;
  ObjectState nearest_teammate;
  ObjectState nearest_opponent;
  ObjectState own_goal;
  ObjectState enemy_goal;
  double sideline_ref_rad = 0;  // theta_ref: 0 moving right (+x), pi moving left
  // The command the trainer gave and the robot executed.
  double forward = 0;  // [-1, 1]
  double strafe = 0;   // [-1, 1]
  double turn = 0;     // [-1, 1]
  int action = 0;      // 0 none, 1 kick, 2 pass
};

struct TrainingLogHeader {
  int version = 1;
  std::string robot;
  std::string behavior;
  std::map<std::string, std::string> bindings;  // e.g. {"object": "ball"}
  std::string source;
};

// The column line, in order; the reader insists on exactly these names.
extern const std::vector<std::string> kColumns;

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;  // message: "file:line: problem"
};

class TrainingLogWriter {
 public:
  // Creates the file with its header, or appends to an existing log whose header matches
  // (same robot and behaviour; otherwise LogError). Throws LogError on I/O failure.
  TrainingLogWriter(const std::string& path, const TrainingLogHeader& header);
  ~TrainingLogWriter();
  TrainingLogWriter(const TrainingLogWriter&) = delete;
  TrainingLogWriter& operator=(const TrainingLogWriter&) = delete;

  // Formats the record into one line and hands it to the kernel in one write(2).
  // Returns false (and counts it) if the write failed. fsyncs every `sync_every` records.
  bool append(const TrainingRecord& record);
  void sync();  // fdatasync now
  std::uint64_t written() const { return written_; }
  std::uint64_t failed() const { return failed_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t written_ = 0;
  std::uint64_t failed_ = 0;
  int sync_every_ = 50;
  std::string line_;        // reused buffer
  bool line_torn_ = false;  // a failed write left part of a line: end it before the next
};

struct TrainingLog {
  std::string path;
  TrainingLogHeader header;
  std::vector<TrainingRecord> records;
  int torn_lines = 0;                  // a last line without its newline (a crash mid-write)
  std::vector<std::string> bad_lines;  // "file:line: problem" for skipped malformed lines
};

// Reads a whole log. A bad header is a LogError ("file:line: problem"); a malformed record
// line is skipped and reported in bad_lines; a torn last line is counted in torn_lines.
// A writer that appends to a log ending in a torn line first ends that line with '\n', so
// after such an append the fragment is no longer last: it is reported in bad_lines, not
// torn_lines. (Only a fragment that lacked nothing but its '\n' reads as a good record:
// `action`, the last column, is a single digit, so a shorter fragment never parses.)
TrainingLog read_training_log(const std::string& path);
// The same for a log already in memory; `path` is what errors and TrainingLog::path name.
TrainingLog parse_training_log(std::string_view text, const std::string& path);

}  // namespace tacit::training
