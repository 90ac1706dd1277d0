#pragma once
// The playing field both the sim bridge and the agents know: dimensions, goals and the
// coloured landmarks used for localisation (sec. IV: a RoboCup field scaled to 2 x 1.5 m).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tacit/geometry.hpp"

namespace tacit {

enum class Team : std::uint8_t { kBlue = 0, kYellow = 1 };  // values match TEAM_* on the wire

std::optional<Team> parse_team(std::string_view name);
const char* team_name(Team t);
inline Team opponent(Team t) { return t == Team::kBlue ? Team::kYellow : Team::kBlue; }

struct Landmark {
  int id = 0;
  std::string name;        // e.g. "beacon_pink_yellow", "goal_yellow"
  Vec2 position;           // m, field frame
  std::string top_colour;  // colour names of the camera's colour table
  std::string bottom_colour;
  double radius_m = 0.05;  // visible half-width
  double height_m = 0.20;
};

struct FieldModel {
  double length_m = 2.0;       // along x, inside the walls
  double width_m = 1.5;        // along y
  double goal_width_m = 0.50;  // the mouth, along y
  double goal_depth_m = 0.15;  // behind the goal line
  double wall_height_m = 0.10;
  // White markings, drawn by the camera and the viewer alike: the centre circle, and a
  // penalty area at each goal line.
  double line_width_m = 0.025;
  double centre_circle_radius_m = 0.18;
  double penalty_area_depth_m = 0.30;       // from the goal line into the field
  double penalty_area_half_width_m = 0.40;  // along y
  std::vector<Landmark> landmarks;

  // The field of the paper's experiments: four two-coloured beacons beside the side lines
  // and the two goals as landmarks (ids 0..5).
  static FieldModel standard();

  double half_length() const { return 0.5 * length_m; }
  double half_width() const { return 0.5 * width_m; }
  // Centre of the goal line of the goal `team` defends (blue defends -x).
  Vec2 own_goal(Team team) const;
  Vec2 enemy_goal(Team team) const { return own_goal(opponent(team)); }
  bool inside(Vec2 p, double margin_m = 0.0) const;
};

}  // namespace tacit
