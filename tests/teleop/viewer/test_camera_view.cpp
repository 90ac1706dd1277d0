// The camera panel of the viewer: a rendered image enlarged, with a box on each sighting.

#include <gtest/gtest.h>

#include "tacit/camera/renderer.hpp"
#include "tacit/viewer/camera_view.hpp"

namespace tacit::viewer {
namespace {

TEST(CameraView, DrawsTheImageEnlargedWithABoxOnEachSighting) {
  const FieldModel field = FieldModel::standard();
  const CameraModel cam = CameraModel::ers7();
  camera::CameraRenderer renderer(field, cam);
  perception::Detector detector(
      field, cam, perception::ColourTable::load_file(perception::ColourTable::shipped()));
  camera::CameraScene scene;
  scene.viewer = {-0.3, 0.0, 0.0};  // the yellow goal ahead, the ball before it
  scene.ball = Vec2{0.2, 0.05};
  cv::Mat image, view;
  renderer.render(scene, image);
  perception::Detections d;
  detector.detect(image, 0.0, d);
  ASSERT_EQ(d.sightings.size(), 2u);  // the goal and the ball

  draw_camera_view(image, d, field, "r1 camera", view);
  ASSERT_EQ(view.size(), cv::Size(cam.width_px * kCameraViewScale,
                                  cam.height_px * kCameraViewScale + kCameraViewHeader_px));
  // The enlarged image: a carpet pixel far from any box keeps its colour.
  EXPECT_EQ(view.at<cv::Vec3b>(view.rows - 2, 2), image.at<cv::Vec3b>(image.rows - 1, 0));
  // Each box's outline is drawn in its kind's colour (magenta landmarks, red ball).
  for (const auto& s : d.sightings) {
    const cv::Vec3b expected =
        s.kind == perception::Sighting::Kind::kBall ? cv::Vec3b(0, 0, 255) : cv::Vec3b(255, 0, 255);
    const int x = s.box.x * kCameraViewScale + s.box.width * kCameraViewScale / 2;
    const int y =
        s.box.y * kCameraViewScale + kCameraViewHeader_px + s.box.height * kCameraViewScale;
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy) found = view.at<cv::Vec3b>(y + dy, x) == expected;
    EXPECT_TRUE(found) << "no outline under sighting kind " << static_cast<int>(s.kind);
  }
}

}  // namespace
}  // namespace tacit::viewer
