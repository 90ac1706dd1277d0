#pragma once
// The sim's camera and the agent's detector together, for the small simulated robot of the
// particle-filter tests (tests/agents/localization/sim_robot.hpp): its landmark sightings
// come from rendered images instead of the geometric model.

#include <vector>

#include "sim_robot.hpp"
#include "tacit/camera/renderer.hpp"
#include "tacit/perception/detector.hpp"

namespace tacit::perception {

class CameraEye {
 public:
  // `field` as the sim draws it; the detector (and the filter that takes its sightings, see
  // seen_field()) also knows the goals' posts.
  explicit CameraEye(const FieldModel& field, camera::CameraNoise noise = {})
      : seen_field_(with_goal_posts(field)),
        renderer_(field, CameraModel::ers7(), noise),
        detector_(seen_field_, CameraModel::ers7(),
                  ColourTable::load_file(ColourTable::shipped())) {}

  // What the robot's camera sees now; `yaw_rate_radps` smears the image.
  const Detections& look(const Pose2& pose, double pan, double yaw_rate_radps,
                         std::uint64_t frame_seed) {
    camera::CameraScene scene;
    scene.viewer = pose;
    scene.head_pan_rad = pan;
    scene.yaw_rate_radps = yaw_rate_radps;
    scene.frame_seed = frame_seed;
    renderer_.render(scene, image_);
    detector_.detect(image_, pan, detections_);
    return detections_;
  }
  const cv::Mat& image() const { return image_; }
  const FieldModel& seen_field() const { return seen_field_; }

 private:
  FieldModel seen_field_;
  camera::CameraRenderer renderer_;
  Detector detector_;
  cv::Mat image_;
  Detections detections_;
};

// One control period of the simulated robot, seen through the camera.
struct CameraStep {
  Pose2 odometry;
  std::vector<localization::LandmarkObservation> observations;
};

inline CameraStep step_with_camera(localization::sim::SimRobot& robot, CameraEye& eye,
                                   double control_period_s, std::uint64_t& frame) {
  const double pan_before = robot.head_pan();
  const localization::sim::SimStep s = robot.step();
  const double yaw_rate =
      (s.odometry.theta + wrap_angle(robot.head_pan() - pan_before)) / control_period_s;
  CameraStep out;
  out.odometry = s.odometry;
  out.observations = eye.look(robot.pose(), robot.head_pan(), yaw_rate, ++frame).landmarks;
  return out;
}

}  // namespace tacit::perception
