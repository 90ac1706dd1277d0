#pragma once
// What the robot's camera sees, as the particle filter and the world model take it: colour
// segmentation with the colour table, connected blobs, and from them the landmarks (a pink
// half stacked on a yellow or blue half is a beacon; a large yellow or blue blob between
// two posts is a goal), the ball (orange) and the other robots (dark bodies under a
// team-coloured jersey). Bearing from the blob's image column (plus the head's pan), range
// from its apparent size or where it meets the carpet, with the camera model (camera_model.hpp)
// and the sizes the field is built with. DDS-free.

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "tacit/camera_model.hpp"
#include "tacit/field.hpp"
#include "tacit/localization/particle_filter.hpp"
#include "tacit/perception/colour_table.hpp"
#include "tacit/world_model/world_model.hpp"

namespace tacit::perception {

// Tunables (units in the names).
struct DetectorParams {
  int min_beacon_half_area_px = 4;  // each coloured half of a beacon
  int min_goal_area_px = 20;
  int min_ball_area_px = 4;
  int min_robot_area_px = 10;
  int max_stack_gap_px = 4;  // between a beacon's halves (blur leaves a seam)
  double max_range_m = 4.0;  // farther sightings are dropped
  double min_range_m = 0.05;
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
  void find_ball(double pan, Detections& out);
  // Range to an upright panel whose top and bottom edges, z_top/z_bottom above the camera,
  // appear at rows v_top/v_bottom of column u (either may be cut off by the image border).
  double panel_range(double u, int v_top, int v_bottom, double z_top, double z_bottom) const;
  bool in_range(double r) const { return r >= params_.min_range_m && r <= params_.max_range_m; }

  FieldModel field_;
  CameraModel camera_;
  ColourTable table_;
  DetectorParams params_;
  int robot_ = 0, orange_ = 0, pink_ = 0, yellow_ = 0, blue_ = 0;
  struct Run {  // pixels [u0, u1] of row v, all of one label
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
