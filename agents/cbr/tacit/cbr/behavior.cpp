#include "tacit/cbr/behavior.hpp"

#include <cmath>

#include "tacit/units.hpp"

namespace tacit::cbr {
namespace {

constexpr InputSpec kORho{"O_rho", "cm", false};
constexpr InputSpec kOTheta{"O_theta", "deg", true};
constexpr InputSpec kRefMinusHeading{"theta_ref-R_theta", "deg", true};

constexpr std::array<InputSpec, 2> kObjectPolar = {kORho, kOTheta};
constexpr std::array<InputSpec, 2> kGoSideline = {kRefMinusHeading, InputSpec{"R_Y", "cm"}};
constexpr std::array<InputSpec, 3> kMoveInParallel = {kRefMinusHeading, InputSpec{"O2_X-R_X", "cm"},
                                                      InputSpec{"O2_Y-R_Y", "cm"}};
constexpr std::array<InputSpec, 4> kDefendObject = {
    InputSpec{"O1_X-R_X", "cm"}, InputSpec{"O1_Y-R_Y", "cm"}, InputSpec{"O2_X-R_X", "cm"},
    InputSpec{"O2_Y-R_Y", "cm"}};

}  // namespace

std::string_view behavior_name(Behavior b) {
  switch (b) {
    case Behavior::kGetObject:
      return "get_object";
    case Behavior::kAvoidObject:
      return "avoid_object";
    case Behavior::kGoSideline:
      return "go_sideline";
    case Behavior::kMoveInParallel:
      return "move_in_parallel";
    case Behavior::kDefendObject:
      return "defend_object";
  }
  return "?";
}

std::optional<Behavior> parse_behavior(std::string_view name) {
  for (Behavior b : kAllBehaviors) {
    if (behavior_name(b) == name) return b;
  }
  return std::nullopt;
}

std::string behavior_names_list() {
  std::string out;
  for (Behavior b : kAllBehaviors) {
    if (!out.empty()) out += ", ";
    out += behavior_name(b);
  }
  return out;
}

std::span<const InputSpec> input_specs(Behavior b) {
  switch (b) {
    case Behavior::kGetObject:
    case Behavior::kAvoidObject:
      return kObjectPolar;
    case Behavior::kGoSideline:
      return kGoSideline;
    case Behavior::kMoveInParallel:
      return kMoveInParallel;
    case Behavior::kDefendObject:
      return kDefendObject;
  }
  return {};
}

double wrap_deg(double deg) {
  double a = std::fmod(deg + 180.0, 360.0);
  if (a < 0) a += 360.0;
  a -= 180.0;
  // fmod of a value just below a multiple of 360 can round up to exactly +180.
  return a >= 180.0 ? -180.0 : a;
}

InputVector compute_inputs(Behavior b, const Situation& s) {
  using units::m_to_cm;
  using units::rad_to_deg;
  InputVector in;
  const auto ref_minus_heading = [&] {
    return wrap_deg(rad_to_deg(s.theta_ref_rad - s.robot.theta));
  };
  switch (b) {
    case Behavior::kGetObject:
    case Behavior::kAvoidObject: {
      const Polar p = polar_from(s.robot, s.object1);
      in.values = {m_to_cm(p.range), wrap_deg(rad_to_deg(p.bearing)), 0, 0};
      in.size = 2;
      break;
    }
    case Behavior::kGoSideline:
      in.values = {ref_minus_heading(), m_to_cm(s.robot.y), 0, 0};
      in.size = 2;
      break;
    case Behavior::kMoveInParallel:
      in.values = {ref_minus_heading(), m_to_cm(s.object2.x - s.robot.x),
                   m_to_cm(s.object2.y - s.robot.y), 0};
      in.size = 3;
      break;
    case Behavior::kDefendObject: {
      // Robot frame: Table I gives no heading input for defend object, so field-frame
      // differences would map one input to many commands (the command is in the robot frame).
      const Vec2 o1 = s.robot.to_local(s.object1), o2 = s.robot.to_local(s.object2);
      in.values = {m_to_cm(o1.x), m_to_cm(o1.y), m_to_cm(o2.x), m_to_cm(o2.y)};
      in.size = 4;
      break;
    }
  }
  return in;
}

}  // namespace tacit::cbr
