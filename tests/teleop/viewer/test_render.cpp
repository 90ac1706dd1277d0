// The renderer draws what the snapshot says where the field frame says: checked pixel by
// pixel on a known snapshot.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tacit/viewer/render.hpp"

namespace tacit::viewer {
namespace {

// Largest per-channel difference between a pixel and a colour.
double distance(const cv::Mat& img, cv::Point p, const cv::Scalar& c) {
  const cv::Vec3b v = img.at<cv::Vec3b>(p);
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(v[i] - c[i]));
  return d;
}

::testing::AssertionResult pixel_is(const cv::Mat& img, cv::Point p, const cv::Scalar& c,
                                    double tolerance = 12) {
  if (!cv::Rect(0, 0, img.cols, img.rows).contains(p)) {
    return ::testing::AssertionFailure() << "pixel " << p << " outside the frame";
  }
  const double d = distance(img, p, c);
  if (d <= tolerance) return ::testing::AssertionSuccess();
  const cv::Vec3b v = img.at<cv::Vec3b>(p);
  return ::testing::AssertionFailure()
         << "pixel " << p << " is BGR(" << int(v[0]) << "," << int(v[1]) << "," << int(v[2])
         << "), expected BGR(" << c[0] << "," << c[1] << "," << c[2] << ")";
}

// Whether something other than `c` is drawn within `radius` px of p (anti-aliased thin
// lines do not always cover the exact pixel).
bool drawn_near(const cv::Mat& img, cv::Point p, const cv::Scalar& c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (distance(img, p + cv::Point(dx, dy), c) > 40) return true;
    }
  }
  return false;
}

constexpr double kHalfPi = 1.5707963267948966;

// r1 (blue) faces up at (-0.5, 0.3) and believes it is 40 cm to the right of that; r3
// (yellow) faces -x; the ball lies in the yellow half, away from everything.
Snapshot known_snapshot() {
  Snapshot s;
  s.game.episode = 3;
  s.game.episode_time_s = 12.4;
  s.game.sim_time_s = 40.2;
  s.game.phase = "running";
  s.game.last_event = "kick-off";
  s.ball = Vec2{0.5, -0.4};
  RobotView r1;
  r1.id = "r1";
  r1.team = Team::kBlue;
  r1.truth = {-0.5, 0.3, kHalfPi};
  r1.estimate = Pose2{-0.1, 0.3, kHalfPi};
  r1.cov_xx = r1.cov_yy = 0.0004;  // 2 cm
  r1.particles = {{0.2, -0.55}, {0.21, -0.55}};
  r1.status_lines = format_status({.mode = "auto",
                                   .controller = "arbiter",
                                   .behaviors = {{"get_object", "ball", 1.0, 17, 3.5}},
                                   .forward = 0.5});
  RobotView r3;
  r3.id = "r3";
  r3.team = Team::kYellow;
  r3.truth = {0.6, 0.1, kPi};
  s.robots = {r1, r3};
  return s;
}

TEST(Render, FrameHasTheProjectionsSizeAndThreeChannels) {
  const Renderer renderer;
  const cv::Mat img = renderer.render(known_snapshot());
  EXPECT_EQ(img.size(), renderer.frame_size());
  EXPECT_EQ(img.size(), cv::Size(1280, 680));
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols % 2, 0);  // video encoders want even sizes
  EXPECT_EQ(img.rows % 2, 0);
}

TEST(Render, FieldFrameIsCentredWithXRightAndYUp) {
  const Renderer renderer;
  const auto& P = renderer.projection();
  const cv::Rect field = P.field_area();
  EXPECT_EQ(P.to_px({0, 0}), (field.tl() + field.br()) / 2);
  EXPECT_GT(P.to_px({0.5, 0}).x, P.to_px({0, 0}).x);
  EXPECT_LT(P.to_px({0, 0.5}).y, P.to_px({0, 0}).y);  // +y is up on screen
  EXPECT_EQ(P.to_px({1, 0}).x - P.to_px({0, 0}).x, 320);
  // The whole field, walls and beacons included, is inside the field area.
  EXPECT_TRUE(field.contains(P.to_px({-1.2, 0.9})));
  EXPECT_TRUE(field.contains(P.to_px({1.2, -0.9})));
}

TEST(Render, CarpetIsGreenInsideTheCentreCircle) {
  const Renderer renderer;
  const cv::Mat img = renderer.render(known_snapshot());
  // Beside the centre spot: the halfway line runs through the spot itself.
  EXPECT_TRUE(pixel_is(img, renderer.projection().to_px({0.08, 0.08}), colour::kCarpet, 0));
  EXPECT_TRUE(pixel_is(img, renderer.projection().to_px({-0.08, -0.08}), colour::kCarpet, 0));
}

TEST(Render, YellowGoalAtPlusXBlueGoalAtMinusX) {
  const Renderer renderer;
  const cv::Mat img = renderer.render(known_snapshot());
  EXPECT_TRUE(pixel_is(img, renderer.projection().to_px({1.07, 0.1}), colour::kYellowTeam, 0));
  EXPECT_TRUE(pixel_is(img, renderer.projection().to_px({-1.07, 0.1}), colour::kBlueTeam, 0));
}

TEST(Render, BallIsOrangeWhereTheSnapshotPutsIt) {
  const Renderer renderer;
  const cv::Mat img = renderer.render(known_snapshot());
  const cv::Point ball = renderer.projection().to_px({0.5, -0.4});
  EXPECT_TRUE(pixel_is(img, ball, colour::kBall, 0));
  EXPECT_TRUE(pixel_is(img, ball + cv::Point(6, 0), colour::kBall, 0));  // 4 cm radius: 13 px
  EXPECT_TRUE(pixel_is(img, ball + cv::Point(0, 25), colour::kCarpet, 0));
  Snapshot no_ball = known_snapshot();
  no_ball.ball.reset();
  EXPECT_TRUE(pixel_is(renderer.render(no_ball), ball, colour::kCarpet, 0));
}

TEST(Render, RobotBodiesAreTeamColouredAlongTheirHeading) {
  const Renderer renderer;
  const auto& P = renderer.projection();
  const cv::Mat img = renderer.render(known_snapshot());
  const Pose2 r1{-0.5, 0.3, kHalfPi};
  // Behind the centre and off the heading tick: body only.
  const cv::Point body = P.to_px(r1.to_world({-0.08, 0.05}));
  EXPECT_TRUE(pixel_is(img, body, colour::kBlueTeam, 0));
  const cv::Vec3b v = img.at<cv::Vec3b>(body);
  EXPECT_GT(v[0], v[2] + 100) << "a blue robot's body is blue";
  // 30 cm long along its heading (up), 18 cm wide: 12 cm to its side is carpet.
  EXPECT_TRUE(pixel_is(img, P.to_px(r1.to_world({0.12, 0.05})), colour::kBlueTeam, 0));
  EXPECT_TRUE(pixel_is(img, P.to_px(r1.to_world({-0.05, 0.14})), colour::kCarpet, 0));
  // The heading tick pokes out of the front.
  EXPECT_TRUE(pixel_is(img, P.to_px(r1.to_world({0.18, 0})), colour::kLine, 30));
  EXPECT_TRUE(
      pixel_is(img, P.to_px(Pose2{0.6, 0.1, kPi}.to_world({-0.08, 0.05})), colour::kYellowTeam, 0));
}

TEST(Render, EstimateIsJoinedToTheTruthByALineOnlyWhenTheyDiffer) {
  const Renderer renderer;
  const auto& P = renderer.projection();
  const cv::Point midway = P.to_px({-0.3, 0.3});
  const cv::Mat img = renderer.render(known_snapshot());
  EXPECT_TRUE(pixel_is(img, midway, colour::kEstimateError, 20));

  Snapshot exact = known_snapshot();
  exact.robots[0].estimate = exact.robots[0].truth;
  EXPECT_TRUE(pixel_is(renderer.render(exact), midway, colour::kCarpet, 0));
  Snapshot none = known_snapshot();
  none.robots[0].estimate.reset();
  EXPECT_TRUE(pixel_is(renderer.render(none), midway, colour::kCarpet, 0));
  // The estimate's outline is drawn where the estimate is: its flank, not its centre.
  const Pose2 est{-0.1, 0.3, kHalfPi};
  EXPECT_TRUE(drawn_near(img, P.to_px(est.to_world({0, 0.09})), colour::kCarpet));
  EXPECT_TRUE(pixel_is(img, P.to_px(est.to_world({-0.06, 0})), colour::kCarpet, 0))
      << "the estimate is an outline, not a filled body";
}

TEST(Render, CovarianceEllipseGrowsWithTheCovariance) {
  const Renderer renderer;
  const auto& P = renderer.projection();
  Snapshot s = known_snapshot();
  s.robots[0].cov_xx = 0.0625 / 4;  // 12.5 cm sigma in x: 2 sigma = 25 cm
  s.robots[0].cov_yy = 0.0004;
  const cv::Mat img = renderer.render(s);
  // 25 cm right of the estimate, on the ellipse; nothing but carpet there without it.
  const cv::Point on_ellipse = P.to_px({0.15, 0.3});
  EXPECT_TRUE(drawn_near(img, on_ellipse, colour::kCarpet));
  EXPECT_FALSE(drawn_near(renderer.render(known_snapshot()), on_ellipse, colour::kCarpet));
}

TEST(Render, ParticlesAreDrawnAsDots) {
  const Renderer renderer;
  const auto& P = renderer.projection();
  const cv::Point p = P.to_px({0.2, -0.55});
  EXPECT_FALSE(pixel_is(renderer.render(known_snapshot()), p, colour::kCarpet, 10));
  Snapshot s = known_snapshot();
  s.robots[0].particles.clear();
  EXPECT_TRUE(pixel_is(renderer.render(s), p, colour::kCarpet, 0));
}

TEST(Render, PanelAndHeaderCarryText) {
  const Renderer renderer;
  const cv::Mat img = renderer.render(known_snapshot());
  const cv::Rect panel = renderer.projection().panel_area() & cv::Rect(0, 60, 1280, 200);
  cv::Mat grey;
  cv::cvtColor(img(panel), grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey > 150), 200) << "no text in the robots' panel";
  cv::cvtColor(img(cv::Rect(0, 0, 700, 40)), grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey > 150), 200) << "no text in the header";
}

TEST(FormatStatus, NamesModeBehavioursCasesAndCommand) {
  const auto lines = format_status(
      {.mode = "auto",
       .controller = "test2_r1",
       .behaviors = {{"get_object", "ball", 0.75, 123, 4.2}, {"avoid_collision", "", 1.0, -1, 0}},
       .forward = 0.5,
       .strafe = -0.1,
       .turn = 0.2,
       .action = 1});
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "mode auto  (test2_r1)");
  EXPECT_EQ(lines[1], "  get_object(ball) w0.75  case 123 d4.2");
  EXPECT_EQ(lines[2], "  avoid_collision w1.00  analytical");
  EXPECT_EQ(lines[3], "  cmd fwd +0.50 str -0.10 turn +0.20 kick");
}

}  // namespace
}  // namespace tacit::viewer
