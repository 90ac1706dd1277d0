#pragma once
// What the robot's camera sees, as the particle filter and the world model take it: colour
// segmentation with the colour table, connected blobs, and from them the landmarks (a pink
// half stacked on a yellow or blue half is a beacon; a large yellow or blue blob between
// two posts is a goal; one post alone, told by the white wall on its outer side, is that post),
// the ball (orange) and the other robots (dark bodies under a team-coloured jersey). Bearing from
// the blob's image column (plus the head's pan), range from its apparent size or where it meets the
// carpet, with the camera model (camera_model.hpp) and the sizes the field is built with. DDS-free.

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "tacit/camera_model.hpp"
#include "tacit/field.hpp"
#include "tacit/localization/particle_filter.hpp"
#include "tacit/perception/colour_table.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::perception {

// The field as the camera's perception knows it: `field` plus each goal's two posts as
// landmarks of their own (ids after the field's, named post_<colour>_+y / post_<colour>_-y,
// at the goal line's ends), so a goal whose other post is out of view still places the robot.
// The particle filter that takes the detector's sightings must be built on this field too.
FieldModel with_goal_posts(FieldModel field);

// Tunables (units in the names).
struct DetectorParams {
  int min_beacon_half_area_px = 4;  // each coloured half of a beacon
  int min_goal_area_px = 20;
  int min_ball_area_px = 4;
  int min_robot_area_px = 10;
  int max_stack_gap_px = 4;       // between a beacon's halves (blur leaves a seam)
  double max_post_range_m = 2.5;  // a lone post's foot is too few rows above the horizon beyond
  double max_range_m = 4.0;       // farther sightings are dropped
  double min_range_m = 0.05;
  // A robot stretch whose top row does not fit its bottom row is part of the body it
  // touches, or nothing (find_robots); false: taken whole, as a robot further away.
  bool robot_rows_must_fit = true;
};

// Where the robot sees something, for drawing (image pixels) and for tests.
struct Sighting {
  enum class Kind { kLandmark, kBall, kRobot } kind = Kind::kLandmark;
  int landmark_id = -1;
  Team team = Team::kBlue;
  cv::Rect box;
  double bearing_rad = 0;  // robot frame
  double range_m = 0;
};

struct Detections {
  std::vector<localization::LandmarkObservation> landmarks;
  std::vector<world_model::ObjectSighting> objects;
  std::vector<Sighting> sightings;
  void clear() {
    landmarks.clear();
    objects.clear();
    sightings.clear();
  }
};

class Detector {
 public:
  // Throws ConfigError (naming the colour table) when it lacks a colour the field needs.
  Detector(const FieldModel& field, const CameraModel& camera, const ColourTable& table,
           const DetectorParams& params = {});

  // One image (BGR, the camera's size) taken with the head panned by `head_pan_rad`.
  void detect(const cv::Mat& bgr, double head_pan_rad, Detections& out);

  const cv::Mat& labels() const { return labels_; }  // the last image, segmented
  const ColourTable& table() const { return table_; }
  const CameraModel& camera() const { return camera_; }

 private:
  struct Blob {
    int cls = 0;    // colour class index
    int label = 0;  // its index
    cv::Rect box;
    int area = 0;
    double cu = 0, cv = 0;  // centroid, pixel coordinates (pixel centres at +0.5)
    bool used = false;
  };
  void find_blobs();
  void find_robots(double pan, Detections& out);
  void find_beacons(double pan, Detections& out);
  void find_goals(double pan, Detections& out);
  // A goal's posts one at a time: a column of the goal's colour on the carpet with the white
  // wall beside its outer side, which tells which post it is. `bottom` holds the goal blob's
  // lowest row per column. found[0] is the post at +y, found[1] the one at -y (id -1: not
  // seen); azimuths in the head frame.
  struct PostSighting {
    int id = -1;
    double range_m = 0, azimuth_rad = 0;
    cv::Rect box;
  };
  void find_posts(std::size_t goal_index, const cv::Rect& box, const int* bottom,
                  PostSighting (&found)[2]);
  bool find_whole_goal(const Landmark& goal, const cv::Rect& box, const int* bottom, double pan,
                       Detections& out);
  // A post's columns [a, b]: around u, as low as it, no wider than a post at `range_m`.
  void post_plateau(const cv::Rect& box, const int* bottom, int u, double range_m, int& a,
                    int& b) const;
  // Whether column u, a goal blob's end (`dir` points outwards), is a post's outer edge: its
  // foot on the carpet, the goal's colour above it (30-70 % of a post's height at the range
  // that foot gives) and the white wall beyond it.
  bool post_edge_at(const int* bottom, int u, int dir) const;
  // Where a post stands whose foot is below the image (close by), head frame: its range from
  // its width in the lowest rows, between the wall on its outer side and the goal's inside,
  // near column u (`out` points outwards). Empty when that is not in view.
  std::optional<Vec2> cut_post_foot(int u, int out, std::uint8_t goal_label) const;
  // The widest run of `blob` in row v.
  int run_width(const Blob& blob, int v) const;
  // How many of the pixels in columns [u0, u1] and rows [v0, v1] (clipped) are white.
  int count_white(int u0, int u1, int v0, int v1) const;
  void find_ball(double pan, Detections& out);
  // Range to an upright panel whose top and bottom edges, z_top/z_bottom above the camera,
  // appear at rows v_top/v_bottom of column u (either may be cut off by the image border).
  double panel_range(double u, int v_top, int v_bottom, double z_top, double z_bottom) const;
  bool in_range(double r) const { return r >= params_.min_range_m && r <= params_.max_range_m; }

  FieldModel field_;
  CameraModel camera_;
  ColourTable table_;
  DetectorParams params_;
  int robot_ = 0, orange_ = 0, pink_ = 0, yellow_ = 0, blue_ = 0, white_ = -1;
  struct GoalPosts {
    int plus_y = -1, minus_y = -1;  // landmark ids of the post at +y and at -y (-1: none)
  };
  std::vector<GoalPosts> posts_;  // by landmark index (goals only)
  struct Run {                    // pixels [u0, u1] of row v, all of one label
    int v, u0, u1;
    std::uint8_t label;
    int parent;  // union-find
    int blob = -1;
  };
  std::array<bool, 256> wanted_{};  // the labels blobs are found for
  std::array<bool, 256> floor_{};   // the labels of the carpet (under a robot's body)
  cv::Mat labels_;
  std::vector<Run> runs_;
  std::vector<int> blob_of_root_;
  std::vector<double> sums_;
  std::vector<Blob> blobs_;
  std::vector<int> bottom_;                // per column: a goal blob's lowest row
  std::vector<int> col_top_, col_bottom_;  // per column: a robot body's top and bottom rows
  struct Stretch {
    int a, b;  // columns [a, b] of one robot's body
    int top, bottom;
  };
  std::vector<Stretch> stretches_;
};

}  // namespace tacit::perception
