#pragma once
// What a controller decides for one control period, and why.

#include <array>
#include <cstdint>
#include <string_view>

namespace tacit::arbiter {

enum class Action : std::uint8_t { kNone = 0, kKick = 1, kPass = 2 };  // = ACTION_* on the wire

struct Activation {
  std::string_view name;          // behaviour
  std::string_view bound_object;  // "ball", "enemy_goal", ...
  double weight = 0;
  int case_id = -1;               // -1: analytical
  double case_distance = 0;
};

inline constexpr std::size_t kMaxActivations = 8;

struct Decision {
  double forward = 0;  // [-1, 1]
  double strafe = 0;   // [-1, 1]
  double turn = 0;     // [-1, 1]
  Action action = Action::kNone;
  std::array<Activation, kMaxActivations> activations{};
  std::size_t activation_count = 0;

  void explain(const Activation& a) {
    if (activation_count < activations.size()) activations[activation_count++] = a;
  }
};

}  // namespace tacit::arbiter
