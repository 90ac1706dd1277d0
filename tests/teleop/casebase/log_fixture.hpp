#pragma once
// Small training logs written with the real TrainingLogWriter, in a per-test directory.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tacit/training/training_log.hpp"

namespace tacit::casebase::testing {

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("tacit_casebase_test_" + std::to_string(::getpid()) + "_" + std::to_string(next_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static inline int next_ = 0;
  std::filesystem::path path_;
};

inline training::TrainingLogHeader header(const std::string& behavior,
                                          std::map<std::string, std::string> bindings) {
  training::TrainingLogHeader h;
  h.robot = "r2";
  h.behavior = behavior;
  h.bindings = std::move(bindings);
  h.source = "test fixture";
  return h;
}

// A get_object run: the robot drives along +x toward a ball at (1, 0), `steps` records
// 1 cm apart; every `invalid_every`-th record has lost the ball; the last `null_tail`
// records are a null command (the trainer let go of the stick).
inline void write_get_object_log(const std::string& path, int steps, int invalid_every = 0,
                                 int null_tail = 0) {
  training::TrainingLogWriter w(path, header("get_object", {{"object", "ball"}}));
  for (int i = 0; i < steps; ++i) {
    training::TrainingRecord r;
    r.seq = static_cast<std::uint64_t>(i + 1);
    r.stamp_s = 0.1 * (i + 1);
    r.robot = {-0.5 + 0.01 * i, 0, 0};
    r.ball = {true, 1.0, 0.0};
    if (invalid_every > 0 && (i + 1) % invalid_every == 0) r.ball.valid = false;
    r.forward = i >= steps - null_tail ? 0.0 : (i < steps / 2 ? 1.0 : 0.5);
    w.append(r);
  }
}

}  // namespace tacit::casebase::testing
