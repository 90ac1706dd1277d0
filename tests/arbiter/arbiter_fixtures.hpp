#pragma once
// Hand-built world models and one-case case-bases for the arbiter tests. A case-base with a
// single case always retrieves it, so each behaviour's output is known exactly.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "tacit/cbr/builder.hpp"
#include "tacit/cbr/case_base.hpp"
#include "tacit/config.hpp"
#include "tacit/field.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::arbiter::test {

using tacit::testing::allocation_count;  // tests/common/allocation_counter.cpp

// Builds a world model for robot r1 of the blue team (attacking +x) at time 10 s (or at()).
class WorldBuilder {
 public:
  explicit WorldBuilder(Pose2 self = {0, 0, 0}) : self_(self) {}
  WorldBuilder& at(double now_s) {
    now_s_ = now_s;
    return *this;
  }
  WorldBuilder& holding_ball() {
    holding_ = true;
    return *this;
  }
  WorldBuilder& ball(Vec2 at) {
    sightings_.push_back(sighting(at, true, Team::kBlue));
    return *this;
  }
  WorldBuilder& opponent(Vec2 at) {
    sightings_.push_back(sighting(at, false, Team::kYellow));
    return *this;
  }
  WorldBuilder& teammate(const std::string& id, Pose2 pose, bool has_ball = false) {
    teammates_.push_back(world_model::Teammate{id, pose, 0.01, has_ball, 0.0});  // stamped at build
    return *this;
  }
  world_model::WorldModel build() const {
    world_model::WorldModel w("r1", Team::kBlue, FieldModel::standard(), {});
    for (auto t : teammates_) {
      t.stamp_s = now_s_;
      w.update_teammate(t, std::nullopt);
    }
    w.update_self(now_s_, self_, 0.01, holding_, sightings_);
    w.expire(now_s_);
    return w;
  }

 private:
  double now_s_ = 10.0;
  world_model::ObjectSighting sighting(Vec2 at, bool is_ball, Team team) const {
    const Polar p = polar_from(self_, at);
    return world_model::ObjectSighting{is_ball, team, p.bearing, p.range};
  }
  Pose2 self_;
  bool holding_ = false;
  std::vector<world_model::ObjectSighting> sightings_;
  std::vector<world_model::Teammate> teammates_;
};

// A private temporary directory, removed with the object.
class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("tacit_arbiter_test_" + std::to_string(::getpid()) + "_" +
               std::to_string(counter()++))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

  // Writes a case-base for `b` whose only case proposes `output`; returns its path.
  std::string case_base(const std::string& name, cbr::Behavior b, cbr::Output output) const {
    cbr::InputVector inputs;
    inputs.size = cbr::input_specs(b).size();
    const std::vector<cbr::Sample> samples{cbr::Sample{inputs, output}};
    const std::string path = file(name);
    cbr::write_case_base(path, cbr::build_case_base(b, samples, {}));
    return path;
  }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = file(name);
    std::ofstream(path) << text;
    return path;
  }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

// The 1-based line of `text` that contains `needle` (0 if none).
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

// Replaces every "{key}" in `text` with `value`.
inline std::string fill(std::string text, const std::string& key, const std::string& value) {
  const std::string token = "{" + key + "}";
  for (auto at = text.find(token); at != std::string::npos; at = text.find(token, at)) {
    text.replace(at, token.size(), value);
    at += value.size();
  }
  return text;
}

}  // namespace tacit::arbiter::test
