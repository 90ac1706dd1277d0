#pragma once
// One robot's camera image with what its perception made of it (DDS-free): the image
// enlarged, a box and a label on every sighting (landmark name, ball, robot and team) with
// its bearing and range, and a header line.

#include <opencv2/core.hpp>
#include <string>

#include "tacit/field.hpp"
#include "tacit/perception/detector.hpp"

namespace tacit::viewer {

inline constexpr int kCameraViewScale = 3;  // 208 x 160 -> 624 x 480 (+ header)
inline constexpr int kCameraViewHeader_px = 24;

// `out` becomes (scale * image) plus the header on top.
void draw_camera_view(const cv::Mat& image, const perception::Detections& detections,
                      const FieldModel& field, const std::string& header, cv::Mat& out);

}  // namespace tacit::viewer
