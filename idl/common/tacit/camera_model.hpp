#pragma once
// The robot's camera as both the sim's renderer and the agent's perception know it: an
// ERS-7-like pinhole (208 x 160 px, 56.9 x 45.2 deg) on a head that pans about the body's
// vertical axis and looks slightly down. Head frame: x forward, y left, z up, origin at the
// camera, which stands above the robot's centre. Pixel (u, v) covers [u, u+1) x [v, v+1),
// u to the right, v down.

#include <cmath>
#include <optional>

#include "tacit/geometry.hpp"

namespace tacit {

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

struct CameraModel {
  int width_px = 208;
  int height_px = 160;
  double hfov_rad = 56.9 * kPi / 180.0;
  double vfov_rad = 45.2 * kPi / 180.0;
  double tilt_rad = 15.0 * kPi / 180.0;  // down from horizontal: the ball stays in view close up
  double height_m = 0.20;                // camera above the carpet

  static CameraModel ers7() { return {}; }

  double fx() const { return 0.5 * width_px / std::tan(0.5 * hfov_rad); }
  double fy() const { return 0.5 * height_px / std::tan(0.5 * vfov_rad); }
  double cx() const { return 0.5 * width_px; }
  double cy() const { return 0.5 * height_px; }

  // The direction (not normalised) through image point (u, v), in the head frame.
  Vec3 ray(double u, double v) const {
    const double x = 1.0, y = -(u - cx()) / fx(), z = -(v - cy()) / fy();
    const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
    return {c * x + s * z, y, -s * x + c * z};
  }
  // Where a head-frame point appears; empty when it is behind (or nearly at) the camera.
  std::optional<Vec2> project(const Vec3& p) const {
    const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
    const double x = c * p.x - s * p.z, z = s * p.x + c * p.z;
    if (x < 1e-3) return std::nullopt;
    return Vec2{cx() - fx() * p.y / x, cy() - fy() * z / x};
  }
  // The azimuth (head frame, counter-clockwise) and elevation of image point (u, v).
  double azimuth(double u, double v) const {
    const Vec3 r = ray(u, v);
    return std::atan2(r.y, r.x);
  }
  double elevation(double u, double v) const {
    const Vec3 r = ray(u, v);
    return std::atan2(r.z, std::hypot(r.x, r.y));
  }
  // Where the ray through (u, v) meets the carpet, head frame (horizontal offsets); empty
  // when it points at or above the horizon.
  std::optional<Vec2> ground_point(double u, double v) const {
    const Vec3 r = ray(u, v);
    if (r.z > -1e-6) return std::nullopt;
    const double t = height_m / -r.z;
    return Vec2{t * r.x, t * r.y};
  }
};

// How things on the field look: the sim's camera paints them so, perception measures them
// so. Robots appear as upright panels through their centres (a dark body, a jersey in the
// team's colour above it); beacons stand on white poles as tall as the walls, their coloured
// part (Landmark::height_m) above, the top colour in its upper half.
struct Appearance {
  static constexpr double ball_radius_m = 0.04;
  static constexpr double post_half_width_m = 0.015;
  static constexpr double robot_half_width_m = 0.12;
  static constexpr double robot_body_bottom_m = 0.02;
  static constexpr double robot_body_top_m = 0.16;
  static constexpr double robot_jersey_top_m = 0.24;
};

}  // namespace tacit
