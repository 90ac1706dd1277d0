#include "tacit/camera/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

namespace tacit::camera {

namespace {

constexpr double kTextureMargin_m = 0.40;
constexpr double kWallSegment_m = 0.20;  // short, so the painter's order holds near robots
constexpr double kPoleHalfWidth_m = 0.02;
constexpr double kNearPlane_m = 0.01;
constexpr int kShift = 4;  // sub-pixel bits for OpenCV's polygon and circle filling
constexpr int kNoiseOffsets = 8192;
constexpr double kFarCarpet_m = 8.0;  // rows whose carpet is farther ahead show the hall

}  // namespace

cv::Vec3b Palette::colour(const std::string& name) const {
  if (name == "pink") return pink;
  if (name == "yellow") return yellow;
  if (name == "blue") return blue;
  return wall;
}

CameraRenderer::CameraRenderer(const FieldModel& field, const CameraModel& camera,
                               const CameraNoise& noise, const Palette& palette)
    : field_(field), camera_(camera), noise_(noise), palette_(palette) {
  build_texture();
  add_static_geometry();
  const int w = camera_.width_px, h = camera_.height_px;
  // Along an image row the carpet point moves linearly with the column (the ray's height
  // does not depend on it): per row, where its first column meets the carpet and the step.
  ground_rows_.resize(static_cast<std::size_t>(h));
  for (int v = 0; v < h; ++v) {
    GroundRow& row = ground_rows_[static_cast<std::size_t>(v)];
    const auto g0 = camera_.ground_point(0.5, v + 0.5), g1 = camera_.ground_point(1.5, v + 0.5);
    row.seen = g0 && g1 && g0->x <= kFarCarpet_m;
    if (!row.seen) continue;
    row.x = static_cast<float>(g0->x);
    row.y0 = static_cast<float>(g0->y);
    row.dy = static_cast<float>(g1->y - g0->y);
  }
  if (noise_.pixel_sigma > 0) {
    std::mt19937_64 rng(0x5eed);
    std::normal_distribution<double> n(0.0, noise_.pixel_sigma);
    noise_up_.resize(static_cast<std::size_t>(w * h * 3 + kNoiseOffsets));
    noise_down_.resize(noise_up_.size());
    for (std::size_t i = 0; i < noise_up_.size(); ++i) {
      const int x = static_cast<int>(std::clamp(n(rng), -127.0, 127.0));
      noise_up_[i] = static_cast<std::uint8_t>(std::max(x, 0));
      noise_down_[i] = static_cast<std::uint8_t>(std::max(-x, 0));
    }
  }
  polygons_.reserve(walls_.size() + 64);
  points_.reserve(16);
}

void CameraRenderer::build_texture() {
  const double half_x = field_.half_length() + kTextureMargin_m;
  const double half_y = field_.half_width() + kTextureMargin_m;
  texture_x0_m_ = -half_x;
  texture_y0_m_ = -half_y;
  const int cols = static_cast<int>(std::ceil(2 * half_x / texture_res_m_));
  const int rows = static_cast<int>(std::ceil(2 * half_y / texture_res_m_));
  texture_.create(rows, cols, CV_8UC3);
  texture_.setTo(cv::Scalar(palette_.carpet));
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((x - texture_x0_m_) / texture_res_m_)),
                     static_cast<int>(std::lround((y - texture_y0_m_) / texture_res_m_)));
  };
  const int thick =
      std::max(1, static_cast<int>(std::lround(field_.line_width_m / texture_res_m_)));
  const cv::Scalar white(palette_.line);
  const double hl = field_.half_length(), hw = field_.half_width();
  // Boundary lines just inside the walls, the half-way line and the centre circle.
  const double in = 0.5 * field_.line_width_m;
  cv::rectangle(texture_, px(-hl + in, -hw + in), px(hl - in, hw - in), white, thick);
  cv::line(texture_, px(0, -hw), px(0, hw), white, thick);
  cv::circle(texture_, px(0, 0),
             static_cast<int>(std::lround(field_.centre_circle_radius_m / texture_res_m_)), white,
             thick);
  for (double s : {-1.0, 1.0}) {  // penalty areas
    const double x0 = s * hl, x1 = s * (hl - field_.penalty_area_depth_m);
    cv::line(texture_, px(x1, -field_.penalty_area_half_width_m),
             px(x1, field_.penalty_area_half_width_m), white, thick);
    cv::line(texture_, px(x0, -field_.penalty_area_half_width_m),
             px(x1, -field_.penalty_area_half_width_m), white, thick);
    cv::line(texture_, px(x0, field_.penalty_area_half_width_m),
             px(x1, field_.penalty_area_half_width_m), white, thick);
  }
  // Per texel: 1 where a line is (the colour is looked up per pixel: a quarter the memory).
  cv::Mat lines;
  cv::inRange(texture_, cv::Scalar(palette_.line), cv::Scalar(palette_.line), lines);
  line_mask_ = lines / 255;
}

void CameraRenderer::add_static_geometry() {
  const double hl = field_.half_length(), hw = field_.half_width();
  const double g = 0.5 * field_.goal_width_m, z = field_.wall_height_m;
  auto wall = [&](Vec2 a, Vec2 b) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / kWallSegment_m)));
    for (int k = 0; k < n; ++k) {
      const Vec2 p = a + (static_cast<double>(k) / n) * (b - a);
      const Vec2 q = a + (static_cast<double>(k + 1) / n) * (b - a);
      Polygon poly;
      poly.corners = {Vec3{p.x, p.y, 0}, Vec3{q.x, q.y, 0}, Vec3{q.x, q.y, z}, Vec3{p.x, p.y, z}};
      poly.colour = palette_.wall;
      for (const Vec2 end : {p, q}) {
        if (std::abs(std::abs(end.y) - g) < 1e-9 && std::abs(std::abs(end.x) - hl) < 1e-9) {
          poly.post = end;
        }
      }
      walls_.push_back(poly);
    }
  };
  wall({-hl, -hw}, {hl, -hw});
  wall({-hl, hw}, {hl, hw});
  for (double s : {-1.0, 1.0}) {
    wall({s * hl, -hw}, {s * hl, -g});
    wall({s * hl, g}, {s * hl, hw});
  }
}

void CameraRenderer::add_panel(Vec2 centre, double half_width, double z0, double z1,
                               cv::Vec3b colour, Vec2 eye) {
  // Upright, facing the camera.
  const Vec2 d = centre - eye;
  const double n = std::max(1e-9, d.norm());
  const Vec2 side{-d.y / n * half_width, d.x / n * half_width};
  const Vec2 a = centre - side, b = centre + side;
  Polygon p;
  p.corners = {Vec3{a.x, a.y, z0}, Vec3{b.x, b.y, z0}, Vec3{b.x, b.y, z1}, Vec3{a.x, a.y, z1}};
  p.colour = colour;
  p.distance = n;
  polygons_.push_back(p);
}

void CameraRenderer::draw_polygon(const Polygon& poly, const Pose2& cam, cv::Mat& out) {
  const double c = std::cos(cam.theta), s = std::sin(cam.theta);
  auto to_head = [&](const Vec3& p) {
    const double dx = p.x - cam.x, dy = p.y - cam.y;
    return Vec3{c * dx + s * dy, -s * dx + c * dy, p.z - camera_.height_m};
  };
  const double ct = std::cos(camera_.tilt_rad), st = std::sin(camera_.tilt_rad);
  auto depth = [&](const Vec3& p) { return ct * p.x - st * p.z; };
  if (poly.count == 0) {  // the ball
    const Vec3 h = to_head(poly.corners[0]);
    const double d = depth(h);
    if (d < kNearPlane_m + Appearance::ball_radius_m) return;
    const auto uv = camera_.project(h);
    if (!uv) return;
    const double r = camera_.fx() * Appearance::ball_radius_m / d;
    if (uv->x < -r || uv->x > camera_.width_px + r || uv->y < -r || uv->y > camera_.height_px + r) {
      return;
    }
    const double scale = 1 << kShift;
    cv::circle(out, cv::Point(static_cast<int>(uv->x * scale), static_cast<int>(uv->y * scale)),
               static_cast<int>(r * scale), cv::Scalar(poly.colour), cv::FILLED, cv::LINE_8,
               kShift);
    return;
  }
  // Sutherland-Hodgman against the near plane, then project.
  std::array<Vec3, 8> in{}, clipped{};
  int n = 0;
  for (int k = 0; k < poly.count; ++k)
    in[static_cast<std::size_t>(k)] = to_head(poly.corners[static_cast<std::size_t>(k)]);
  for (int k = 0; k < poly.count; ++k) {
    const Vec3& a = in[static_cast<std::size_t>(k)];
    const Vec3& b = in[static_cast<std::size_t>((k + 1) % poly.count)];
    const double da = depth(a) - kNearPlane_m, db = depth(b) - kNearPlane_m;
    if (da >= 0) clipped[static_cast<std::size_t>(n++)] = a;
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      clipped[static_cast<std::size_t>(n++)] =
          Vec3{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
    }
  }
  if (n < 3) return;
  points_.clear();
  const double scale = 1 << kShift;
  bool any_inside = false;
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (int k = 0; k < n; ++k) {
    const auto uv = camera_.project(clipped[static_cast<std::size_t>(k)]);
    if (!uv) return;
    umin = std::min(umin, uv->x);
    umax = std::max(umax, uv->x);
    vmin = std::min(vmin, uv->y);
    vmax = std::max(vmax, uv->y);
    const double lim = 1e5;  // keeps the fixed-point coordinates in range
    points_.emplace_back(static_cast<int>(std::clamp(uv->x, -lim, lim) * scale),
                         static_cast<int>(std::clamp(uv->y, -lim, lim) * scale));
  }
  any_inside = umax >= 0 && umin <= camera_.width_px && vmax >= 0 && vmin <= camera_.height_px;
  if (!any_inside) return;
  cv::fillConvexPoly(out, points_.data(), static_cast<int>(points_.size()), cv::Scalar(poly.colour),
                     cv::LINE_8, kShift);
}

void CameraRenderer::render(const CameraScene& scene, cv::Mat& out) {
  const int w = camera_.width_px, h = camera_.height_px;
  out.create(h, w, CV_8UC3);
  const Pose2 cam{scene.viewer.x, scene.viewer.y,
                  wrap_angle(scene.viewer.theta + scene.head_pan_rad)};
  const Vec2 eye = cam.position();

  // The carpet, through the ground plane.
  const float c = static_cast<float>(std::cos(cam.theta)),
              s = static_cast<float>(std::sin(cam.theta));
  const float ex = static_cast<float>(eye.x - texture_x0_m_),
              ey = static_cast<float>(eye.y - texture_y0_m_);
  const float inv = static_cast<float>(1.0 / texture_res_m_);
  const int tc = line_mask_.cols, tr = line_mask_.rows;
  const cv::Vec3b bg = palette_.background;  // the floor beyond the carpet, and the hall
  const cv::Vec3b carpet_colour = palette_.carpet, line_colour = palette_.line;
  for (int v = 0; v < h; ++v) {
    cv::Vec3b* row = out.ptr<cv::Vec3b>(v);
    const GroundRow& g = ground_rows_[static_cast<std::size_t>(v)];
    if (!g.seen) {
      std::fill(row, row + w, bg);
      continue;
    }
    // Texel coordinates of the row's first column and their step per column.
    float tx = (ex + c * g.x - s * g.y0) * inv, ty = (ey + s * g.x + c * g.y0) * inv;
    const float dtx = -s * g.dy * inv, dty = c * g.dy * inv;
    for (int u = 0; u < w; ++u, tx += dtx, ty += dty) {
      const int ix = static_cast<int>(tx), iy = static_cast<int>(ty);
      row[u] = (ix >= 0 && iy >= 0 && ix < tc && iy < tr)
                   ? (line_mask_.ptr<std::uint8_t>(iy)[ix] ? line_colour : carpet_colour)
                   : bg;
    }
  }

  // Everything standing on it, far to near.
  polygons_.clear();
  for (Polygon p : walls_) {
    const Vec2 mid{0.5 * (p.corners[0].x + p.corners[1].x),
                   0.5 * (p.corners[0].y + p.corners[1].y)};
    p.distance = (mid - eye).norm();
    if (p.post) p.distance = std::max(p.distance, (*p.post - eye).norm() + 1e-3);
    polygons_.push_back(p);
  }
  const double g = 0.5 * field_.goal_width_m, zg = field_.wall_height_m;
  for (const Landmark& lm : field_.landmarks) {
    if (lm.name.rfind("goal_", 0) == 0) {
      const double sx = lm.position.x > 0 ? 1.0 : -1.0;
      const double xl = lm.position.x, xb = lm.position.x + sx * field_.goal_depth_m;
      const cv::Vec3b colour = palette_.colour(lm.top_colour);
      Polygon back;
      back.corners = {Vec3{xb, -g, 0}, Vec3{xb, g, 0}, Vec3{xb, g, zg}, Vec3{xb, -g, zg}};
      back.colour = colour;
      back.distance = (Vec2{xb, 0} - eye).norm();
      polygons_.push_back(back);
      for (double sy : {-1.0, 1.0}) {
        Polygon side;
        const double y = sy * g;
        side.corners = {Vec3{xl, y, 0}, Vec3{xb, y, 0}, Vec3{xb, y, zg}, Vec3{xl, y, zg}};
        const bool inner = sy > 0 ? eye.y < y : eye.y > y;
        side.colour = inner ? colour : palette_.wall;
        side.distance = (Vec2{0.5 * (xl + xb), y} - eye).norm();
        polygons_.push_back(side);
        add_panel({xl, y}, Appearance::post_half_width_m, 0.0, zg, colour, eye);
      }
    } else {
      const double z0 = field_.wall_height_m, zm = z0 + 0.5 * lm.height_m, z1 = z0 + lm.height_m;
      add_panel(lm.position, kPoleHalfWidth_m, 0.0, z0, palette_.wall, eye);
      add_panel(lm.position, lm.radius_m, z0, zm, palette_.colour(lm.bottom_colour), eye);
      add_panel(lm.position, lm.radius_m, zm, z1, palette_.colour(lm.top_colour), eye);
    }
  }
  for (const SceneRobot& r : scene.others) {
    add_panel(r.pose.position(), Appearance::robot_half_width_m, Appearance::robot_body_bottom_m,
              Appearance::robot_body_top_m, palette_.robot_body, eye);
    add_panel(r.pose.position(), Appearance::robot_half_width_m, Appearance::robot_body_top_m,
              Appearance::robot_jersey_top_m,
              r.team == Team::kBlue ? palette_.blue : palette_.yellow, eye);
  }
  if (scene.ball) {
    Polygon b;
    b.count = 0;
    b.corners[0] = Vec3{scene.ball->x, scene.ball->y, Appearance::ball_radius_m};
    b.colour = palette_.ball;
    b.distance = (*scene.ball - eye).norm();
    polygons_.push_back(b);
  }
  std::stable_sort(polygons_.begin(), polygons_.end(),
                   [](const Polygon& a, const Polygon& b) { return a.distance > b.distance; });
  for (const Polygon& p : polygons_) draw_polygon(p, cam, out);

  // The sensor.
  const int blur = static_cast<int>(
      std::lround(std::abs(scene.yaw_rate_radps) * noise_.exposure_s * camera_.fx()));
  if (blur >= 2) cv::blur(out, out, cv::Size(blur, 1));
  if (!noise_up_.empty()) {
    // Every byte plus its noise, saturated: the positive part added, the negative subtracted.
    const int total = w * h * 3;
    const std::size_t offset = scene.frame_seed % kNoiseOffsets;
    cv::Mat bytes = out.reshape(1, 1);
    cv::add(bytes, cv::Mat(1, total, CV_8U, noise_up_.data() + offset), bytes);
    cv::subtract(bytes, cv::Mat(1, total, CV_8U, noise_down_.data() + offset), bytes);
  }
}

}  // namespace tacit::camera
