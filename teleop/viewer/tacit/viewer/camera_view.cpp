#include "tacit/viewer/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace tacit::viewer {

void draw_camera_view(const cv::Mat& image, const perception::Detections& detections,
                      const FieldModel& field, const std::string& header, cv::Mat& out) {
  const int s = kCameraViewScale, top = kCameraViewHeader_px;
  out.create(image.rows * s + top, image.cols * s, CV_8UC3);
  out.setTo(cv::Scalar(30, 30, 30));
  if (!image.empty()) {
    cv::Mat view = out(cv::Rect(0, top, image.cols * s, image.rows * s));
    cv::resize(image, view, view.size(), 0, 0, cv::INTER_NEAREST);
  }
  cv::putText(out, header, {6, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(230, 230, 230), 1,
              cv::LINE_AA);
  for (const auto& d : detections.sightings) {
    std::string what;
    cv::Scalar colour;
    switch (d.kind) {
      case perception::Sighting::Kind::kLandmark:
        what = d.landmark_id >= 0 && d.landmark_id < static_cast<int>(field.landmarks.size())
                   ? field.landmarks[static_cast<std::size_t>(d.landmark_id)].name
                   : "landmark";
        colour = cv::Scalar(255, 0, 255);
        break;
      case perception::Sighting::Kind::kBall:
        what = "ball";
        colour = cv::Scalar(0, 0, 255);
        break;
      case perception::Sighting::Kind::kRobot:
        what = std::string("robot ") + team_name(d.team);
        colour = cv::Scalar(0, 255, 255);
        break;
    }
    const cv::Rect box(d.box.x * s, d.box.y * s + top, d.box.width * s, d.box.height * s);
    cv::rectangle(out, box, cv::Scalar(0, 0, 0), 3);
    cv::rectangle(out, box, colour, 1);
    std::replace(what.begin(), what.end(), '_', ' ');  // the Hershey font has no underscore
    char text[96];
    std::snprintf(text, sizeof text, "%s %.0f deg %.2f m", what.c_str(),
                  d.bearing_rad * 180.0 / 3.14159265358979, d.range_m);
    const cv::Point at(box.x, std::max(top + 12, box.y - 4));
    cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
  }
}

}  // namespace tacit::viewer
