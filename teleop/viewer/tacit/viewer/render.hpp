#pragma once
// Draws one top-down frame of the game (like the paper's Fig. 3 and 4) from a plain
// snapshot: the field with its goals and beacons, the ball, every robot's true pose, its
// estimate with covariance and particle cloud, a header line and a side panel per robot.
// Knows nothing of DDS; the viewer process fills the snapshot from the topics.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tacit/field.hpp"
#include "tacit/geometry.hpp"

namespace tacit::viewer {

// One behaviour behind a robot's command (AgentStatus.behaviors).
struct BehaviorView {
  std::string name;
  std::string bound_object;
  double weight = 0;
  int case_id = -1;          // -1: analytical, no case
  double case_distance = 0;  // in case-base units (cm, degrees)
};

// What a robot says about its own decision (AgentStatus).
struct StatusView {
  std::string mode;  // "auto", "training", "stopped"
  std::string controller;
  std::vector<BehaviorView> behaviors;
  double forward = 0, strafe = 0, turn = 0;  // [-1, 1]
  int action = 0;                            // ACTION_*: 0 none, 1 kick, 2 pass
};

// The side-panel lines for one robot's status: mode, behaviours with weights and the case
// behind each, the command axes.
std::vector<std::string> format_status(const StatusView& status);

struct RobotView {
  std::string id;
  Team team = Team::kBlue;
  Pose2 truth;
  bool holding_ball = false;
  std::optional<Pose2> estimate;              // none until the robot has published one
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;  // m^2, of the estimate's position
  std::vector<Vec2> particles;                // m, field frame; may be empty
  std::vector<std::string> status_lines;      // side panel, under the robot's title
};

struct GameView {
  std::optional<std::uint32_t> episode;  // none: the sim's warm-up, or no sim yet
  double episode_time_s = 0;
  double sim_time_s = 0;
  int score_blue = 0;
  int score_yellow = 0;
  std::string phase;  // "running", "goal", ..., "warm-up", "waiting for the sim"
  std::string last_event;
};

struct Snapshot {
  GameView game;
  std::optional<Vec2> ball;
  std::vector<RobotView> robots;
};

struct RenderOptions {
  double px_per_m = 320;   // field scale
  double margin_m = 0.25;  // drawn around the field, beyond the walls' inner faces
  int header_px = 40;      // the header line above the field
  int panel_px = 480;      // the robots' panel right of the field
  double robot_length_m = 0.30;
  double robot_width_m = 0.18;
  double ball_radius_m = 0.04;
  double sigma_scale = 2.0;  // the covariance ellipse is drawn at this many sigmas
};

// Colours (BGR), public so tests can check pixels against them.
namespace colour {
inline const cv::Scalar kCarpet{50, 135, 45};
inline const cv::Scalar kLine{255, 255, 255};
inline const cv::Scalar kBall{0, 140, 255};
inline const cv::Scalar kBlueTeam{220, 90, 20};
inline const cv::Scalar kYellowTeam{0, 215, 255};
inline const cv::Scalar kEstimateError{40, 40, 230};
}  // namespace colour

// Field frame (m) <-> image pixels. Origin at the centre spot, +x right (towards the
// yellow goal), +y up on screen.
class FieldProjection {
 public:
  explicit FieldProjection(const FieldModel& field, const RenderOptions& options = {});
  cv::Point to_px(Vec2 p) const;
  cv::Point2d to_px_subpixel(Vec2 p) const;
  int length_px(double metres) const;
  cv::Size frame_size() const { return frame_; }
  cv::Rect field_area() const { return field_area_; }  // the part of the frame with the field
  cv::Rect panel_area() const;
  const RenderOptions& options() const { return options_; }

 private:
  RenderOptions options_;
  cv::Size frame_;
  cv::Rect field_area_;
  cv::Point2d centre_px_;
};

class Renderer {
 public:
  explicit Renderer(FieldModel field = FieldModel::standard(), RenderOptions options = {});
  // Draws the snapshot into `frame` (resized to frame_size(), CV_8UC3).
  void render(const Snapshot& snapshot, cv::Mat& frame) const;
  cv::Mat render(const Snapshot& snapshot) const;
  cv::Size frame_size() const { return projection_.frame_size(); }
  const FieldProjection& projection() const { return projection_; }

 private:
  void draw_field(cv::Mat& img) const;
  void draw_particles(cv::Mat& img, const RobotView& robot) const;
  void draw_estimate(cv::Mat& img, const RobotView& robot) const;
  void draw_robot(cv::Mat& img, const RobotView& robot) const;
  void draw_label(cv::Mat& img, const RobotView& robot) const;
  void draw_ball(cv::Mat& img, Vec2 ball) const;
  void draw_header(cv::Mat& img, const GameView& game) const;
  void draw_panel(cv::Mat& img, const Snapshot& snapshot) const;

  FieldModel field_;
  FieldProjection projection_;
};

cv::Scalar team_colour(Team team);

}  // namespace tacit::viewer
