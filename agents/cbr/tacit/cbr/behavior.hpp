#pragma once
// The learnt behaviours and their case inputs (paper, Table I), in the paper's units
// (cm, degrees). The SI -> paper conversion goes through tacit/units.hpp, here only.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tacit/geometry.hpp"

namespace tacit::cbr {

// Avoid collision is analytical (not learnt) and so is not listed.
enum class Behavior { kGetObject, kAvoidObject, kGoSideline, kMoveInParallel, kDefendObject };

inline constexpr std::array<Behavior, 5> kAllBehaviors = {
    Behavior::kGetObject, Behavior::kAvoidObject, Behavior::kGoSideline, Behavior::kMoveInParallel,
    Behavior::kDefendObject};

// "get_object", "avoid_object", "go_sideline", "move_in_parallel", "defend_object".
std::string_view behavior_name(Behavior b);
std::optional<Behavior> parse_behavior(std::string_view name);
std::string behavior_names_list();  // "get_object, avoid_object, ..." for error messages

inline constexpr std::size_t kMaxInputs = 4;  // defend object has the most (Table I)

// One component of a behaviour's input instance.
struct InputSpec {
  std::string_view name;  // as in Table I, e.g. "O_theta", "theta_ref-R_theta"
  std::string_view unit;  // "cm" or "deg"
  bool angle = false;     // wraps at +-180 deg; differences are taken the short way round
};

// Table I, in order (In_1 .. In_4).
std::span<const InputSpec> input_specs(Behavior b);

// A behaviour's input instance, in paper units. Fixed capacity: no allocation.
struct InputVector {
  std::array<double, kMaxInputs> values{};
  std::size_t size = 0;

  double operator[](std::size_t i) const { return values[i]; }
  double& operator[](std::size_t i) { return values[i]; }
  std::span<const double> view() const { return {values.data(), size}; }
};

// What a behaviour perceives, in SI units in the field frame (REP-103: x forward/right
// along the field, angles counter-clockwise). Which objects are used depends on the
// behaviour (Table I):
//   get_object, avoid_object: object1 (O)
//   go_sideline:              theta_ref_rad
//   move_in_parallel:         theta_ref_rad, object2 (O2, e.g. the teammate)
//   defend_object:            object1 (to defend, e.g. own goal), object2 (the attacker)
struct Situation {
  Pose2 robot;               // R_X, R_Y (m), R_theta (rad)
  Vec2 object1;              // m
  Vec2 object2;              // m
  double theta_ref_rad = 0;  // 0 moving right (+x), pi moving left
};

// The input instance of Table I in paper units:
//   O_rho   = range robot->object (cm)
//   O_theta = bearing of the object relative to the robot heading, wrapped (deg)
//   theta_ref - R_theta wrapped (deg); R_Y (cm); move_in_parallel's O2_X - R_X, O2_Y - R_Y
//   (cm, field frame: its heading input makes the command well defined);
//   defend_object's Ok_X - R_X, Ok_Y - R_Y (cm) in the robot frame (x ahead, y left), since
//   Table I gives it no heading input and its command is in the robot frame.
// Angle inputs are in [-180, 180).
InputVector compute_inputs(Behavior b, const Situation& s);

// Wraps degrees to [-180, 180).
double wrap_deg(double deg);

}  // namespace tacit::cbr
