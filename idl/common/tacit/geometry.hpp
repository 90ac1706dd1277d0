#pragma once
// Planar geometry in SI units (metres, radians), REP-103 conventions.

#include <cmath>
#include <numbers>

namespace tacit {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

struct Vec2 {
  double x = 0;
  double y = 0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  double norm() const { return std::hypot(x, y); }
  double angle() const { return std::atan2(y, x); }
  friend double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
  friend double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }  // z of a x b
};

struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;
  Vec2 position() const { return {x, y}; }
  // A point given in this pose's frame, expressed in the parent frame.
  Vec2 to_world(Vec2 local) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y};
  }
  // A parent-frame point expressed in this pose's frame.
  Vec2 to_local(Vec2 world) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = world.x - x, dy = world.y - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  // Composes this pose with an increment given in this pose's frame.
  Pose2 compose(const Pose2& delta) const {
    const Vec2 p = to_world({delta.x, delta.y});
    return {p.x, p.y, wrap_angle(theta + delta.theta)};
  }
  // The increment that takes `from` to this pose, in `from`'s frame.
  Pose2 relative_to(const Pose2& from) const {
    const Vec2 p = from.to_local({x, y});
    return {p.x, p.y, wrap_angle(theta - from.theta)};
  }
};

// Range and bearing of a world point as seen from a pose.
struct Polar {
  double range = 0;
  double bearing = 0;
};
inline Polar polar_from(const Pose2& from, Vec2 world) {
  const Vec2 l = from.to_local(world);
  return {l.norm(), std::atan2(l.y, l.x)};
}

}  // namespace tacit
