#pragma once
// The synthetic camera: what one robot's ERS-7-like camera sees of the field, drawn into a
// small BGR image (DDS-free; the sim bridge's shell sends it on the robot's sensing topic).
//
// The scene: green carpet with white lines (texture lookup per pixel through the ground
// plane), white walls, two-coloured beacons on white poles, goals whose inner faces are the
// goal's colour (posts included) and whose outer faces are white, an orange ball, and the
// other robots as dark upright panels through their centres with a team-coloured jersey on
// top. Everything but the carpet is a convex polygon (or the ball's disc) drawn far to near.
// Optional per-pixel noise and a horizontal motion blur proportional to the camera's turn
// rate. No exceptions, and no allocation of its own per frame once the image has its size.

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tacit/camera_model.hpp"
#include "tacit/field.hpp"
#include "tacit/geometry.hpp"

namespace tacit::camera {

// The colours things are painted in (BGR). The shipped colour table
// (deploy/perception/colour_table.yaml) classifies them.
struct Palette {
  cv::Vec3b carpet{40, 140, 30};
  cv::Vec3b line{245, 245, 245};
  cv::Vec3b wall{235, 235, 235};
  cv::Vec3b background{120, 110, 100};  // beyond the walls: classified as nothing
  cv::Vec3b ball{0, 110, 255};
  cv::Vec3b pink{180, 60, 255};
  cv::Vec3b yellow{0, 225, 235};
  cv::Vec3b blue{230, 140, 0};
  cv::Vec3b robot_body{45, 45, 45};
  cv::Vec3b colour(const std::string& name) const;  // "pink", "yellow", "blue"; else wall
};

struct CameraNoise {
  double pixel_sigma = 3.0;   // grey levels, per channel (0: none)
  double exposure_s = 0.004;  // motion blur: the image smears by turn rate * exposure (0: none)
};

struct SceneRobot {
  Pose2 pose;
  Team team = Team::kBlue;
};

struct CameraScene {
  Pose2 viewer;                        // the robot that looks (field frame)
  double head_pan_rad = 0;             // camera direction relative to its body
  double yaw_rate_radps = 0;           // the camera's turn rate (body + head), for the blur
  std::span<const SceneRobot> others;  // every other robot
  std::optional<Vec2> ball;
  std::uint64_t frame_seed = 0;  // noise for this frame
};

class CameraRenderer {
 public:
  CameraRenderer(const FieldModel& field, const CameraModel& camera, const CameraNoise& noise = {},
                 const Palette& palette = {});

  // Draws the scene into `out` (re-allocated only when its size or type differs).
  void render(const CameraScene& scene, cv::Mat& out);

  const CameraModel& camera() const { return camera_; }
  const Palette& palette() const { return palette_; }

 private:
  struct Polygon {
    std::array<Vec3, 4> corners;  // field frame, z up from the carpet; the ball: its centre
    int count = 4;                // 0: the ball's disc
    cv::Vec3b colour;
    double distance = 0;  // painter's order
    // A wall segment that ends at a goal post: drawn before the post (which stands in front
    // of the wall's end) however near its middle is.
    std::optional<Vec2> post;
  };
  void build_texture();
  void add_static_geometry();
  void draw_polygon(const Polygon& p, const Pose2& cam, cv::Mat& out);
  void add_panel(Vec2 centre, double half_width, double z0, double z1, cv::Vec3b colour, Vec2 eye);

  FieldModel field_;
  CameraModel camera_;
  CameraNoise noise_;
  Palette palette_;
  cv::Mat texture_;    // the carpet, top down
  cv::Mat line_mask_;  // the same, 1 where a line is
  double texture_res_m_ = 0.005;
  double texture_x0_m_ = 0, texture_y0_m_ = 0;
  struct GroundRow {
    bool seen = false;     // the row meets the carpet (below the horizon, not too far)
    float x = 0;           // head frame: how far ahead, the same along the row
    float y0 = 0, dy = 0;  // to the left at the row's first pixel centre, and per column
  };
  std::vector<GroundRow> ground_rows_;
  std::vector<Polygon> walls_;                       // the white walls, in short segments
  std::vector<Polygon> polygons_;                    // this frame's, sorted
  std::vector<std::uint8_t> noise_up_, noise_down_;  // the noise's positive, negative parts
  std::vector<cv::Point> points_;
};

}  // namespace tacit::camera
