#include "tacit/viewer/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "tacit/units.hpp"

namespace tacit::viewer {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kOutside{38, 38, 38};
const cv::Scalar kPanel{30, 30, 30};
const cv::Scalar kWall{190, 190, 190};
const cv::Scalar kDark{20, 20, 20};
const cv::Scalar kText{235, 235, 235};
const cv::Scalar kDimText{170, 170, 170};

cv::Scalar named_colour(const std::string& name) {
  if (name == "pink") return {180, 105, 255};
  if (name == "yellow") return colour::kYellowTeam;
  if (name == "blue") return colour::kBlueTeam;
  if (name == "green") return {0, 160, 0};
  if (name == "orange") return colour::kBall;
  return {128, 128, 128};
}

cv::Scalar lighter(const cv::Scalar& c, double amount) {
  return {c[0] + (255 - c[0]) * amount, c[1] + (255 - c[1]) * amount, c[2] + (255 - c[2]) * amount};
}

// Text with a dark halo, legible on carpet, goals and robots alike.
void halo_text(cv::Mat& img, const std::string& text, cv::Point at, double scale,
               const cv::Scalar& colour) {
  cv::putText(img, text, at, kFont, scale, kDark, 3, cv::LINE_AA);
  cv::putText(img, text, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// Shortens `text` with ".." until it fits `max_px` at `scale`.
std::string fit_text(std::string text, double scale, int max_px) {
  int baseline = 0;
  if (cv::getTextSize(text, kFont, scale, 1, &baseline).width <= max_px) return text;
  while (text.size() > 2) {
    text.pop_back();
    if (cv::getTextSize(text + "..", kFont, scale, 1, &baseline).width <= max_px) break;
  }
  return text + "..";
}

std::string format(const char* fmt, auto... args) {
  std::array<char, 160> buf{};
  std::snprintf(buf.data(), buf.size(), fmt, args...);
  return buf.data();
}

const char* action_name(int action) {
  switch (action) {
    case 1:
      return "kick";
    case 2:
      return "pass";
    default:
      return "";
  }
}

}  // namespace

cv::Scalar team_colour(Team team) {
  return team == Team::kBlue ? colour::kBlueTeam : colour::kYellowTeam;
}

std::vector<std::string> format_status(const StatusView& status) {
  std::vector<std::string> lines;
  lines.push_back("mode " + (status.mode.empty() ? std::string("?") : status.mode) +
                  (status.controller.empty() ? "" : "  (" + status.controller + ")"));
  if (status.behaviors.empty()) lines.push_back("  no behaviour active");
  for (const auto& b : status.behaviors) {
    std::string line = "  " + b.name;
    if (!b.bound_object.empty()) line += "(" + b.bound_object + ")";
    line += format(" w%.2f", b.weight);
    line += b.case_id >= 0 ? format("  case %d d%.1f", b.case_id, b.case_distance)
                           : std::string("  analytical");
    lines.push_back(line);
  }
  lines.push_back(format("  cmd fwd %+.2f str %+.2f turn %+.2f %s", status.forward, status.strafe,
                         status.turn, action_name(status.action)));
  return lines;
}

FieldProjection::FieldProjection(const FieldModel& field, const RenderOptions& options)
    : options_(options) {
  const int w =
      static_cast<int>(std::lround((field.length_m + 2 * options.margin_m) * options.px_per_m));
  const int h =
      static_cast<int>(std::lround((field.width_m + 2 * options.margin_m) * options.px_per_m));
  field_area_ = cv::Rect(0, options.header_px, w, h);
  // Video encoders want even dimensions.
  const int fw = w + options.panel_px, fh = h + options.header_px;
  frame_ = cv::Size(fw + fw % 2, fh + fh % 2);
  centre_px_ = {field_area_.x + 0.5 * w, field_area_.y + 0.5 * h};
}

cv::Point2d FieldProjection::to_px_subpixel(Vec2 p) const {
  return {centre_px_.x + p.x * options_.px_per_m, centre_px_.y - p.y * options_.px_per_m};
}

cv::Point FieldProjection::to_px(Vec2 p) const {
  const cv::Point2d q = to_px_subpixel(p);
  return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
}

int FieldProjection::length_px(double metres) const {
  return static_cast<int>(std::lround(metres * options_.px_per_m));
}

cv::Rect FieldProjection::panel_area() const {
  return {field_area_.br().x, 0, frame_.width - field_area_.br().x, frame_.height};
}

Renderer::Renderer(FieldModel field, RenderOptions options)
    : field_(std::move(field)), projection_(field_, options) {}

cv::Mat Renderer::render(const Snapshot& snapshot) const {
  cv::Mat frame;
  render(snapshot, frame);
  return frame;
}

void Renderer::render(const Snapshot& snapshot, cv::Mat& frame) const {
  frame.create(frame_size(), CV_8UC3);
  frame.setTo(kOutside);
  draw_field(frame);
  // Particles under the bodies, estimates over them: an outline and its error line stay
  // visible where they overlap the truth.
  for (const auto& r : snapshot.robots) draw_particles(frame, r);
  for (const auto& r : snapshot.robots) draw_robot(frame, r);
  for (const auto& r : snapshot.robots) draw_estimate(frame, r);
  if (snapshot.ball) draw_ball(frame, *snapshot.ball);
  for (const auto& r : snapshot.robots) draw_label(frame, r);
  draw_header(frame, snapshot.game);
  draw_panel(frame, snapshot);
}

void Renderer::draw_field(cv::Mat& img) const {
  const auto& P = projection_;
  const double hl = field_.half_length(), hw = field_.half_width();
  const double wall = 0.03, gd = field_.goal_depth_m, gw = 0.5 * field_.goal_width_m;
  const int line = std::max(2, P.length_px(0.008));

  // Carpet, walls around it with a gap at each goal mouth, then the goals behind it.
  cv::rectangle(img, P.to_px({-hl, hw}), P.to_px({hl, -hw}), colour::kCarpet, cv::FILLED);
  cv::rectangle(img, P.to_px({-hl - wall, hw + wall}), P.to_px({hl + wall, hw}), kWall, cv::FILLED);
  cv::rectangle(img, P.to_px({-hl - wall, -hw}), P.to_px({hl + wall, -hw - wall}), kWall,
                cv::FILLED);
  for (const double side : {-1.0, 1.0}) {
    const double x_in = side * hl, x_out = side * (hl + wall);
    cv::rectangle(img, P.to_px({x_in, hw}), P.to_px({x_out, gw}), kWall, cv::FILLED);
    cv::rectangle(img, P.to_px({x_in, -gw}), P.to_px({x_out, -hw}), kWall, cv::FILLED);
  }
  for (const auto& lm : field_.landmarks) {
    if (lm.name.rfind("goal_", 0) != 0) continue;
    const double side = lm.position.x >= 0 ? 1.0 : -1.0;
    const cv::Scalar c = named_colour(lm.top_colour);
    cv::rectangle(img, P.to_px({side * hl, gw}), P.to_px({side * (hl + gd), -gw}), c, cv::FILLED);
    // The net's frame: back and sides.
    cv::rectangle(img, P.to_px({side * hl, gw + wall}), P.to_px({side * (hl + gd + wall), gw}),
                  kWall, cv::FILLED);
    cv::rectangle(img, P.to_px({side * hl, -gw}), P.to_px({side * (hl + gd + wall), -gw - wall}),
                  kWall, cv::FILLED);
    cv::rectangle(img, P.to_px({side * (hl + gd), gw + wall}),
                  P.to_px({side * (hl + gd + wall), -gw - wall}), kWall, cv::FILLED);
  }

  // Lines: boundary, halfway line, centre circle and spot, penalty areas.
  cv::rectangle(img, P.to_px({-hl, hw}), P.to_px({hl, -hw}), colour::kLine, line, cv::LINE_AA);
  cv::line(img, P.to_px({0, hw}), P.to_px({0, -hw}), colour::kLine, line, cv::LINE_AA);
  cv::circle(img, P.to_px({0, 0}), P.length_px(field_.centre_circle_radius_m), colour::kLine, line,
             cv::LINE_AA);
  const double pa_depth = field_.penalty_area_depth_m;
  const double pa_half = field_.penalty_area_half_width_m;
  for (const double side : {-1.0, 1.0}) {
    cv::rectangle(img, P.to_px({side * hl, pa_half}), P.to_px({side * (hl - pa_depth), -pa_half}),
                  colour::kLine, line, cv::LINE_AA);
  }

  // Beacons: two-coloured posts seen from above (the top colour inside, the bottom
  // colour as the ring), labelled with their landmark id.
  for (const auto& lm : field_.landmarks) {
    const cv::Point c = P.to_px(lm.position);
    if (lm.name.rfind("goal_", 0) == 0) {
      const double side = lm.position.x >= 0 ? 1.0 : -1.0;
      const cv::Point label = P.to_px({lm.position.x + side * 0.5 * gd, lm.position.y});
      halo_text(img, "L" + std::to_string(lm.id), label + cv::Point(-9, 5), 0.42, kText);
      continue;
    }
    const int r = std::max(6, P.length_px(lm.radius_m));
    cv::circle(img, c, r, named_colour(lm.bottom_colour), cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, r / 2, named_colour(lm.top_colour), cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, r, kDark, 1, cv::LINE_AA);
    const int dx = lm.position.x >= 0 ? r + 4 : -r - 24;
    halo_text(img, "L" + std::to_string(lm.id), c + cv::Point(dx, 5), 0.42, kText);
  }
}

namespace {

std::array<cv::Point, 4> body_corners(const FieldProjection& P, const Pose2& pose, double length,
                                      double width) {
  const double hx = 0.5 * length, hy = 0.5 * width;
  return {P.to_px(pose.to_world({hx, hy})), P.to_px(pose.to_world({-hx, hy})),
          P.to_px(pose.to_world({-hx, -hy})), P.to_px(pose.to_world({hx, -hy}))};
}

}  // namespace

void Renderer::draw_particles(cv::Mat& img, const RobotView& robot) const {
  const cv::Scalar tint = lighter(team_colour(robot.team), 0.45);
  for (const Vec2& p : robot.particles) {
    const cv::Point q = projection_.to_px(p);
    cv::rectangle(img, q - cv::Point(1, 1), q + cv::Point(1, 1), tint, cv::FILLED);
  }
}

void Renderer::draw_estimate(cv::Mat& img, const RobotView& robot) const {
  const auto& P = projection_;
  const auto& o = P.options();
  const cv::Scalar tint = lighter(team_colour(robot.team), 0.45);
  if (!robot.estimate) return;
  const Pose2& est = *robot.estimate;

  // The covariance ellipse of the position at sigma_scale sigmas.
  const double a = robot.cov_xx, b = robot.cov_xy, c = robot.cov_yy;
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && a >= 0 && c >= 0) {
    const double mean = 0.5 * (a + c), diff = std::hypot(0.5 * (a - c), b);
    const double major = std::sqrt(std::max(0.0, mean + diff));
    const double minor = std::sqrt(std::max(0.0, mean - diff));
    const double angle = 0.5 * std::atan2(2 * b, a - c);  // field frame, rad
    const cv::Size axes(std::max(1, P.length_px(o.sigma_scale * major)),
                        std::max(1, P.length_px(o.sigma_scale * minor)));
    // Screen y points down: angles turn the other way.
    cv::ellipse(img, P.to_px(est.position()), axes, -units::rad_to_deg(angle), 0, 360, tint, 1,
                cv::LINE_AA);
  }

  // The error: a line from the estimate to the truth.
  cv::line(img, P.to_px(est.position()), P.to_px(robot.truth.position()), colour::kEstimateError, 2,
           cv::LINE_AA);
  const auto corners = body_corners(P, est, o.robot_length_m, o.robot_width_m);
  cv::polylines(img, corners, true, tint, 2, cv::LINE_AA);
  cv::line(img, P.to_px(est.position()), P.to_px(est.to_world({0.5 * o.robot_length_m + 0.04, 0})),
           tint, 1, cv::LINE_AA);
}

void Renderer::draw_robot(cv::Mat& img, const RobotView& robot) const {
  const auto& P = projection_;
  const auto& o = P.options();
  const auto corners = body_corners(P, robot.truth, o.robot_length_m, o.robot_width_m);
  cv::fillConvexPoly(img, corners, team_colour(robot.team), cv::LINE_AA);
  cv::polylines(img, corners, true, kDark, 1, cv::LINE_AA);
  if (robot.holding_ball) {
    cv::polylines(img, corners, true, colour::kBall, 2, cv::LINE_AA);
  }
  // Heading tick: from the centre through the front, a little beyond the body.
  cv::line(img, P.to_px(robot.truth.position()),
           P.to_px(robot.truth.to_world({0.5 * o.robot_length_m + 0.06, 0})), kDark, 4,
           cv::LINE_AA);
  cv::line(img, P.to_px(robot.truth.position()),
           P.to_px(robot.truth.to_world({0.5 * o.robot_length_m + 0.06, 0})), colour::kLine, 2,
           cv::LINE_AA);
}

void Renderer::draw_label(cv::Mat& img, const RobotView& robot) const {
  // The id above the body, clear of it whatever the heading.
  const auto& o = projection_.options();
  const cv::Point c = projection_.to_px(robot.truth.position());
  const int reach = projection_.length_px(0.5 * std::hypot(o.robot_length_m, o.robot_width_m));
  int baseline = 0;
  const cv::Size text = cv::getTextSize(robot.id, kFont, 0.55, 1, &baseline);
  halo_text(img, robot.id, c + cv::Point(-text.width / 2, -reach - 4), 0.55, kText);
}

void Renderer::draw_ball(cv::Mat& img, Vec2 ball) const {
  const auto& P = projection_;
  const int r = std::max(4, P.length_px(P.options().ball_radius_m));
  cv::circle(img, P.to_px(ball), r, colour::kBall, cv::FILLED, cv::LINE_AA);
  cv::circle(img, P.to_px(ball), r, kDark, 1, cv::LINE_AA);
}

void Renderer::draw_header(cv::Mat& img, const GameView& game) const {
  const int h = projection_.options().header_px;
  cv::rectangle(img, cv::Rect(0, 0, img.cols, h), kDark, cv::FILLED);
  std::string text;
  if (game.episode) text = format("episode %u   t %.1f s   ", *game.episode, game.episode_time_s);
  text += format("blue %d : %d yellow", game.score_blue, game.score_yellow);
  if (!game.phase.empty()) text += "   " + game.phase;
  if (!game.last_event.empty() && game.last_event != game.phase) {
    text += "   last: " + game.last_event;
  }
  const int baseline_y = h / 2 + 7;
  cv::putText(img, text, {12, baseline_y}, kFont, 0.6, kText, 1, cv::LINE_AA);
  const std::string sim = format("sim %.1f s", game.sim_time_s);
  int baseline = 0;
  const int w = cv::getTextSize(sim, kFont, 0.5, 1, &baseline).width;
  cv::putText(img, sim, {img.cols - w - 12, baseline_y}, kFont, 0.5, kDimText, 1, cv::LINE_AA);
}

void Renderer::draw_panel(cv::Mat& img, const Snapshot& snapshot) const {
  const cv::Rect area = projection_.panel_area() & cv::Rect(0, 0, img.cols, img.rows);
  const int top = projection_.options().header_px;
  cv::rectangle(img, cv::Rect(area.x, top, area.width, area.height - top), kPanel, cv::FILLED);
  const int x0 = area.x + 14, max_w = area.width - 24;
  const int line_h = 18, legend_h = 3 * line_h + 10;
  const int bottom = area.y + area.height - legend_h;
  int y = top + 24;
  for (const auto& r : snapshot.robots) {
    if (y > bottom) break;
    cv::rectangle(img, cv::Rect(x0, y - 12, 14, 14), team_colour(r.team), cv::FILLED);
    std::string title = r.id + "  " + team_name(r.team);
    if (r.estimate) {
      const double err =
          units::m_to_cm(std::hypot(r.estimate->x - r.truth.x, r.estimate->y - r.truth.y));
      title += format("   est. error %.1f cm", err);
      title +=
          format("  sd %.1f cm", units::m_to_cm(std::sqrt(std::max(0.0, r.cov_xx + r.cov_yy))));
    } else {
      title += "   no estimate";
    }
    cv::putText(img, fit_text(title, 0.52, max_w - 22), {x0 + 22, y}, kFont, 0.52, kText, 1,
                cv::LINE_AA);
    y += line_h + 2;
    for (const auto& line : r.status_lines) {
      if (y > bottom) {
        cv::putText(img, "  ..", {x0, y}, kFont, 0.45, kDimText, 1, cv::LINE_AA);
        break;
      }
      cv::putText(img, fit_text(line, 0.45, max_w), {x0, y}, kFont, 0.45, kDimText, 1, cv::LINE_AA);
      y += line_h;
    }
    y += 12;
  }
  // Legend.
  int ly = bottom + line_h;
  cv::line(img, {area.x + 8, bottom - 4}, {area.x + area.width - 8, bottom - 4}, {70, 70, 70}, 1);
  cv::putText(img, "filled: truth   outline: estimate", {x0, ly}, kFont, 0.42, kDimText, 1,
              cv::LINE_AA);
  ly += line_h;
  cv::line(img, {x0, ly - 4}, {x0 + 24, ly - 4}, colour::kEstimateError, 2, cv::LINE_AA);
  cv::putText(img, format("error    ellipse: %.0f sigma", projection_.options().sigma_scale),
              {x0 + 32, ly}, kFont, 0.42, kDimText, 1, cv::LINE_AA);
  ly += line_h;
  cv::putText(img, "dots: particles   orange: ball", {x0, ly}, kFont, 0.42, kDimText, 1,
              cv::LINE_AA);
}

}  // namespace tacit::viewer
