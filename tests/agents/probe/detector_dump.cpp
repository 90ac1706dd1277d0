// detector_dump IMAGE.ppm PAN U0 U1 V0 V1: the detector's labels over a window of a dumped
// camera image (test2_probe -v writes them) and what it reports. A diagnostic.
#include <cstdio>
#include <fstream>
#include <string>

#include "tacit/perception/detector.hpp"
using namespace tacit;
int main(int argc, char** argv) {
  std::ifstream in(argv[1], std::ios::binary);
  std::string magic;
  int w, h, mx;
  in >> magic >> w >> h >> mx;
  in.get();
  cv::Mat bgr(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      unsigned char rgb[3];
      in.read((char*)rgb, 3);
      bgr.at<cv::Vec3b>(v, u) = {rgb[2], rgb[1], rgb[0]};
    }
  const FieldModel field = perception::with_goal_posts(FieldModel::standard());
  perception::Detector d(field, CameraModel::ers7(),
                         perception::ColourTable::load_file(perception::ColourTable::shipped()));
  perception::Detections out;
  d.detect(bgr, std::stod(argv[2]), out);
  int u0 = std::stoi(argv[3]), u1 = std::stoi(argv[4]), v0 = std::stoi(argv[5]),
      v1 = std::stoi(argv[6]);
  for (int v = v0; v <= v1; ++v) {
    std::printf("%3d ", v);
    for (int u = u0; u <= u1; ++u) std::printf("%d", (int)d.labels().at<std::uint8_t>(v, u));
    std::printf("\n");
  }
  for (auto& s : out.sightings)
    std::printf("kind %d id %d team %d box(%d,%d %dx%d) r %.2f b %.2f\n", (int)s.kind,
                s.landmark_id, (int)s.team, s.box.x, s.box.y, s.box.width, s.box.height, s.range_m,
                s.bearing_rad);
  for (size_t i = 0; i < d.table().classes().size(); ++i)
    std::printf("%zu=%s ", i + 1, d.table().classes()[i].name.c_str());
  std::printf("\n");
}
