#include "tacit/field.hpp"

#include <cmath>

namespace tacit {

std::optional<Team> parse_team(std::string_view name) {
  if (name == "blue") return Team::kBlue;
  if (name == "yellow") return Team::kYellow;
  return std::nullopt;
}

const char* team_name(Team t) { return t == Team::kBlue ? "blue" : "yellow"; }

FieldModel FieldModel::standard() {
  FieldModel f;
  const double bx = 0.60, by = 0.85;  // beacons stand 10 cm outside the side walls
  f.landmarks = {
      {0, "beacon_pink_yellow", {-bx, by}, "pink", "yellow", 0.05, 0.20},
      {1, "beacon_yellow_pink", {bx, by}, "yellow", "pink", 0.05, 0.20},
      {2, "beacon_pink_blue", {-bx, -by}, "pink", "blue", 0.05, 0.20},
      {3, "beacon_blue_pink", {bx, -by}, "blue", "pink", 0.05, 0.20},
      {4, "goal_blue", {-f.half_length(), 0.0}, "blue", "blue", 0.5 * f.goal_width_m, 0.10},
      {5, "goal_yellow", {f.half_length(), 0.0}, "yellow", "yellow", 0.5 * f.goal_width_m,
       0.10},
  };
  return f;
}

Vec2 FieldModel::own_goal(Team team) const {
  return {team == Team::kBlue ? -half_length() : half_length(), 0.0};
}

bool FieldModel::inside(Vec2 p, double margin_m) const {
  return std::abs(p.x) <= half_length() - margin_m && std::abs(p.y) <= half_width() - margin_m;
}

}  // namespace tacit
