// The detector on images rendered by the sim's camera from known poses: every landmark fully
// in view is found with its bearing within 2 degrees and its range within 10 %, nothing is
// reported that is not there, and the ball and the robots are found with their team. A goal
// post is a landmark of its own (with_goal_posts): found when its goal is not.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tacit/camera/renderer.hpp"
#include "tacit/perception/detector.hpp"

namespace tacit::perception {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kBearingTolerance_rad = 2.0 * kDeg;
constexpr double kRangeTolerance = 0.10;

bool is_post(const Landmark& lm) { return lm.name.rfind("post_", 0) == 0; }

struct Rig {
  explicit Rig(camera::CameraNoise noise = {})
      : field(with_goal_posts(FieldModel::standard())),
        cam(CameraModel::ers7()),
        renderer(FieldModel::standard(), cam, noise),
        detector(field, cam, ColourTable::load_file(ColourTable::shipped())) {}

  Detections look(const Pose2& pose, double pan, std::optional<Vec2> ball = std::nullopt,
                  std::vector<camera::SceneRobot> others = {}, double yaw_rate = 0,
                  std::uint64_t seed = 1) {
    camera::CameraScene scene;
    scene.viewer = pose;
    scene.head_pan_rad = pan;
    scene.yaw_rate_radps = yaw_rate;
    scene.others = others;
    scene.ball = ball;
    scene.frame_seed = seed;
    renderer.render(scene, image);
    Detections d;
    detector.detect(image, pan, d);
    return d;
  }

  // Whether a head-frame point is inside the image, `margin_px` from its border.
  bool in_image(const Pose2& pose, double pan, Vec2 p, double z, double margin_px) const {
    const Pose2 head{pose.x, pose.y, pose.theta + pan};
    const Vec2 l = head.to_local(p);
    const auto uv = cam.project({l.x, l.y, z - cam.height_m});
    return uv && uv->x >= margin_px && uv->x <= cam.width_px - margin_px && uv->y >= margin_px &&
           uv->y <= cam.height_px - margin_px;
  }
  // Wholly in view: a beacon's coloured part, both of a goal's posts down to the carpet, or
  // a post down to the carpet with the wall beside it (within max_post_range_m).
  bool fully_in_view(const Pose2& pose, double pan, const Landmark& lm) const {
    const Pose2 head{pose.x, pose.y, pose.theta + pan};
    if (is_post(lm)) {
      if (polar_from(pose, lm.position).range > DetectorParams{}.max_post_range_m) return false;
      // Its sides and 6 px beyond them (the wall on one, the goal on the other) in view.
      const double margin_px = 6 + cam.fx() * lm.radius_m / polar_from(pose, lm.position).range;
      return in_image(pose, pan, lm.position, 0.0, margin_px) &&
             in_image(pose, pan, lm.position, lm.height_m, margin_px);
    }
    if (lm.name.rfind("goal_", 0) == 0) {
      for (double sy : {-1.0, 1.0}) {
        const Vec2 post{lm.position.x, sy * 0.5 * field.goal_width_m};
        if (!in_image(pose, pan, post, 0.0, 3) || !in_image(pose, pan, post, lm.height_m, 3)) {
          return false;
        }
      }
      return true;
    }
    const Vec2 d = lm.position - head.position();
    const Vec2 side{-d.y / d.norm() * lm.radius_m, d.x / d.norm() * lm.radius_m};
    const double z0 = field.wall_height_m, z1 = z0 + lm.height_m;
    for (const Vec2 p : {lm.position - side, lm.position + side}) {
      if (!in_image(pose, pan, p, z0, 2) || !in_image(pose, pan, p, z1, 2)) return false;
    }
    return true;
  }
  // Any part of it in the horizontal field of view.
  bool partly_in_view(const Pose2& pose, double pan, const Landmark& lm) const {
    const Polar p = polar_from({pose.x, pose.y, pose.theta + pan}, lm.position);
    const double half = std::atan2(lm.radius_m, p.range);
    return std::abs(p.bearing) < 0.5 * cam.hfov_rad + half;
  }

  FieldModel field;
  CameraModel cam;
  camera::CameraRenderer renderer;
  Detector detector;
  cv::Mat image;
};

struct SweepResult {
  int in_view = 0, found = 0, reported = 0;
  int posts_in_view = 0, posts_found = 0, posts_found_or_goal = 0;  // (also counted above)
};

// Poses all over the field, every heading, three pan angles.
SweepResult sweep(Rig& rig, double yaw_rate) {
  SweepResult out;
  std::uint64_t seed = 0;
  for (double x = -0.8; x <= 0.81; x += 0.2) {
    for (double y = -0.6; y <= 0.61; y += 0.2) {
      for (int k = 0; k < 12; ++k) {
        for (double pan : {-1.0, 0.0, 1.0}) {
          const Pose2 pose{x, y, wrap_angle(k * kPi / 6 + 0.1)};
          const Detections d = rig.look(pose, pan, std::nullopt, {}, yaw_rate, ++seed);
          for (const auto& o : d.landmarks) {
            ++out.reported;
            const Landmark& lm = rig.field.landmarks[static_cast<std::size_t>(o.landmark_id)];
            const Polar truth = polar_from(pose, lm.position);
            SCOPED_TRACE(lm.name + " from " + std::to_string(x) + "," + std::to_string(y) + "," +
                         std::to_string(pose.theta) + " pan " + std::to_string(pan));
            EXPECT_TRUE(rig.partly_in_view(pose, pan, lm)) << "invented";
            EXPECT_LE(std::abs(wrap_angle(o.bearing_rad - truth.bearing)), kBearingTolerance_rad);
            EXPECT_LE(std::abs(o.range_m - truth.range), kRangeTolerance * truth.range)
                << "range " << o.range_m << " truth " << truth.range;
          }
          for (const Landmark& lm : rig.field.landmarks) {
            if (!rig.fully_in_view(pose, pan, lm)) continue;
            ++out.in_view;
            bool found = false;
            for (const auto& o : d.landmarks) found = found || o.landmark_id == lm.id;
            out.found += found;
            if (is_post(lm)) {
              ++out.posts_in_view;
              bool goal = false;
              for (const auto& o : d.landmarks) {
                const Landmark& l = rig.field.landmarks[static_cast<std::size_t>(o.landmark_id)];
                goal = goal || (l.name.rfind("goal_", 0) == 0 && l.top_colour == lm.top_colour);
              }
              out.posts_found += found;
              out.posts_found_or_goal += found || goal;
              out.found += goal && !found;
            }
          }
        }
      }
    }
  }
  return out;
}

TEST(Detector, FindsLandmarksFromKnownPosesWithinTolerances) {
  Rig rig;
  const SweepResult r = sweep(rig, 0.0);
  std::printf(
      "landmarks fully in view %d, found %d, reported %d; posts in view %d, found %d, found or "
      "their goal %d\n",
      r.in_view, r.found, r.reported, r.posts_in_view, r.posts_found, r.posts_found_or_goal);
  ASSERT_GT(r.in_view, 300);  // the sweep does look at things
  EXPECT_GE(r.found, 0.97 * r.in_view);
}

TEST(Detector, FindsLandmarksWithMotionBlur) {
  Rig rig;  // default exposure; the head sweeping at 2 rad/s smears the image
  const SweepResult r = sweep(rig, 2.0);
  std::printf(
      "landmarks fully in view %d, found %d, reported %d; posts in view %d, found %d, found or "
      "their goal %d\n",
      r.in_view, r.found, r.reported, r.posts_in_view, r.posts_found, r.posts_found_or_goal);
  EXPECT_GE(r.found, 0.95 * r.in_view);
}

TEST(Detector, ReportsNoLandmarkWhenNoneIsInView) {
  Rig rig;
  // Towards the +y wall from near it, between the beacons; and the -y corner from close by.
  for (const Pose2 pose :
       {Pose2{0.0, 0.5, kPi / 2}, Pose2{0.0, -0.5, -kPi / 2}, Pose2{0.85, 0.6, 0.3}}) {
    for (const Landmark& lm : rig.field.landmarks) ASSERT_FALSE(rig.partly_in_view(pose, 0, lm));
    const Detections d = rig.look(pose, 0.0);
    EXPECT_TRUE(d.landmarks.empty()) << d.landmarks.size() << " landmark(s), first id "
                                     << (d.landmarks.empty() ? -1 : d.landmarks[0].landmark_id);
  }
}

TEST(Detector, FindsTheBall) {
  Rig rig;
  int seen = 0;
  for (double dist : {0.3, 0.5, 0.8, 1.2, 1.6}) {
    for (double b : {-0.35, 0.0, 0.2}) {
      const Pose2 pose{-0.7, 0.1, 0.0};  // the farthest ball is still on the field
      const Vec2 ball = pose.to_world({dist * std::cos(b), dist * std::sin(b)});
      const Detections d = rig.look(pose, 0.0, ball);
      ASSERT_EQ(d.objects.size(), 1u) << "ball at " << dist << " m, " << b << " rad";
      EXPECT_TRUE(d.objects[0].is_ball);
      EXPECT_LE(std::abs(wrap_angle(d.objects[0].bearing_rad - b)), kBearingTolerance_rad);
      EXPECT_LE(std::abs(d.objects[0].range_m - dist), kRangeTolerance * dist)
          << "ball at " << dist << " m, " << b << " rad";
      ++seen;
    }
  }
  EXPECT_EQ(seen, 15);
  // Behind the robot: not seen.
  EXPECT_TRUE(rig.look({0, 0, 0}, 0.0, Vec2{-0.5, 0}).objects.empty());
}

TEST(Detector, FindsRobotsWithTheirTeamAndTakesNoJerseyForAGoal) {
  Rig rig;
  const Pose2 pose{0.0, -0.3, kPi / 2};  // looking towards +y: no goal in view
  for (Team team : {Team::kBlue, Team::kYellow}) {
    for (double dist : {0.5, 0.8, 0.95}) {  // the last near the far wall
      const Vec2 other{0.15, pose.y + dist};
      const Detections d = rig.look(pose, 0.0, std::nullopt, {{{other.x, other.y, 0.0}, team}});
      const Polar truth = polar_from(pose, other);
      ASSERT_EQ(d.objects.size(), 1u);
      EXPECT_FALSE(d.objects[0].is_ball);
      EXPECT_EQ(d.objects[0].team, team);
      EXPECT_LE(std::abs(wrap_angle(d.objects[0].bearing_rad - truth.bearing)),
                kBearingTolerance_rad);
      EXPECT_LE(std::abs(d.objects[0].range_m - truth.range), kRangeTolerance * truth.range);
      for (const auto& l : d.landmarks) {
        EXPECT_EQ(
            rig.field.landmarks[static_cast<std::size_t>(l.landmark_id)].name.rfind("goal", 0),
            std::string::npos);
      }
    }
  }
}

// Two robots whose bodies meet in the image, one partly in front of the other or both side
// by side, are two sightings, each with its own team (one blob between them, with the
// jerseys mixed, was what the detector reported).
TEST(Detector, TellsApartRobotsWhoseBodiesMeetInTheImage) {
  Rig rig;
  const Pose2 pose{-0.6, 0.0, 0.0};
  struct Case {
    Vec2 a, b;  // relative to the viewer: x ahead, y left
  };
  for (const Case c : {Case{{0.6, 0.05}, {0.95, -0.12}},  // the farther one half hidden
                       Case{{0.7, -0.06}, {1.1, 0.15}},   // the other way round
                       Case{{0.8, 0.13}, {0.8, -0.13}},   // side by side, shoulder to shoulder
                       Case{{1.2, 0.0}, {1.5, 0.2}}}) {   // farther away
    for (const auto& [ta, tb] :
         {std::pair{Team::kBlue, Team::kYellow}, std::pair{Team::kYellow, Team::kBlue},
          std::pair{Team::kBlue, Team::kBlue}}) {
      const Vec2 a = pose.to_world(c.a), b = pose.to_world(c.b);
      const Detections d =
          rig.look(pose, 0.0, std::nullopt, {{{a.x, a.y, 0.4}, ta}, {{b.x, b.y, -1.0}, tb}});
      SCOPED_TRACE(::testing::Message()
                   << "robots at " << c.a.x << "," << c.a.y << " and " << c.b.x << "," << c.b.y);
      ASSERT_EQ(d.objects.size(), 2u);
      for (const auto& [where, team] : {std::pair{a, ta}, std::pair{b, tb}}) {
        const Polar truth = polar_from(pose, where);
        const auto it =
            std::min_element(d.objects.begin(), d.objects.end(), [&](const auto& x, const auto& y) {
              return std::abs(wrap_angle(x.bearing_rad - truth.bearing)) <
                     std::abs(wrap_angle(y.bearing_rad - truth.bearing));
            });
        EXPECT_EQ(it->team, team);
        EXPECT_LE(std::abs(wrap_angle(it->bearing_rad - truth.bearing)), kBearingTolerance_rad);
        EXPECT_LE(std::abs(it->range_m - truth.range), kRangeTolerance * truth.range);
      }
    }
  }
}

// A robot holding the ball (the ball at its nose, in front of its body) is one robot.
TEST(Detector, ARobotHoldingTheBallIsOneRobot) {
  Rig rig;
  const Pose2 pose{-0.6, 0.1, 0.0};
  for (double dist : {0.5, 0.8, 1.2}) {
    for (double heading : {kPi, kPi - 0.6, kPi + 0.9}) {
      const Pose2 holder{pose.x + dist, pose.y, heading};
      const Vec2 ball = holder.to_world({0.19, 0.0});
      const Detections d = rig.look(pose, 0.0, ball, {{holder, Team::kYellow}}, 2.0);
      int robots = 0, balls = 0;
      for (const auto& o : d.objects) (o.is_ball ? balls : robots)++;
      EXPECT_EQ(robots, 1) << "at " << dist << " m, heading " << heading;
      EXPECT_EQ(balls, 1) << "at " << dist << " m, heading " << heading;
    }
  }
}

// A robot close by (0.25-0.6 m, as in a tackle) at any bearing across the view and just
// beyond its sides, turned any way, with the head turning: each robot reported stands where
// the robot is (within 0.15 m + 25 % of its range). Its body's upright edges lean in the
// image (the camera looks down), so the columns beside it show only its top corners or only
// its lower part: those once made a small robot 2-4 m away, a ghost in the world model.
TEST(Detector, ANearRobotIsNeverTakenForAFarOne) {
  Rig rig;
  const Pose2 pose{-0.3, 0.0, 0.0};
  const double half_fov = 0.5 * rig.cam.hfov_rad;
  int scenes = 0, reported = 0;
  for (double dist : {0.25, 0.32, 0.4, 0.5, 0.6}) {
    for (double b = -half_fov - 0.4; b <= half_fov + 0.4; b += 0.08) {
      for (double heading : {0.0, 0.7, 1.6, 2.5}) {
        const Pose2 other{pose.x + dist * std::cos(b), pose.y + dist * std::sin(b), heading};
        const Detections d =
            rig.look(pose, 0.0, std::nullopt, {{other, Team::kYellow}}, 1.5, ++scenes);
        for (const auto& o : d.objects) {
          if (o.is_ball) continue;
          ++reported;
          const Vec2 at = pose.to_world(
              {o.range_m * std::cos(o.bearing_rad), o.range_m * std::sin(o.bearing_rad)});
          EXPECT_LT((at - other.position()).norm(), 0.15 + 0.25 * dist)
              << "robot at " << dist << " m, bearing " << b << ", heading " << heading
              << ": reported at range " << o.range_m << " bearing " << o.bearing_rad;
        }
      }
    }
  }
  EXPECT_GT(reported, scenes / 2);  // most of them are seen at all
}

// At the goal's corners and in front of its mouth, with a keeper standing in the mouth (as
// test 2's defender does) or not: every goal or post reported is where it is. The goal's blob
// ends where the keeper's body hides the rest of it, or, seen from beside the goal, where its
// side wall hides the far side's foot; neither end is a post, yet the goal's centre was put
// between it and the near post (0.2-0.5 m off; the robot then believed itself in the mouth).
TEST(Detector, AGoalPartlyHiddenIsNotPlacedByTheEndOfWhatIsSeen) {
  Rig rig;
  int reported = 0, wrong = 0, scenes = 0, wrong_keeper = 0;
  for (double x : {0.55, 0.7, 0.8, 0.88}) {
    for (double y : {-0.6, -0.45, -0.32, -0.15, 0.0, 0.15, 0.32, 0.45, 0.6}) {
      for (double off : {-0.45, -0.25, 0.0, 0.25, 0.45}) {  // the goal's centre off the view's
        for (int keeper = 0; keeper < 4; ++keeper) {
          const double pan = 0.5 * off;
          const Vec2 goal{rig.field.half_length(), 0.0};
          const Pose2 pose{x, y, wrap_angle((goal - Vec2{x, y}).angle() + off - pan)};
          std::vector<camera::SceneRobot> others;
          if (keeper > 0) {
            const double ky = (keeper - 2) * 0.1;
            others.push_back({{0.95, ky, kPi}, Team::kYellow});
          }
          const Detections d = rig.look(pose, pan, std::nullopt, others, 0.0, ++scenes);
          for (const auto& o : d.landmarks) {
            const Landmark& lm = rig.field.landmarks[static_cast<std::size_t>(o.landmark_id)];
            if (lm.top_colour != "yellow" || lm.bottom_colour != "yellow") continue;
            ++reported;
            const Polar truth = polar_from(pose, lm.position);
            const bool ok =
                std::abs(wrap_angle(o.bearing_rad - truth.bearing)) <= kBearingTolerance_rad &&
                std::abs(o.range_m - truth.range) <= kRangeTolerance * truth.range;
            wrong += !ok;
            wrong_keeper += !ok && keeper > 0;
            EXPECT_TRUE(ok) << lm.name << " from " << x << "," << y << " off " << off
                            << (keeper ? " keeper" : "") << ": range " << o.range_m << " bearing "
                            << o.bearing_rad << ", truth " << truth.range << " " << truth.bearing;
          }
        }
      }
    }
  }
  std::printf("goal or post sightings %d, wrong %d (%d with a keeper)\n", reported, wrong,
              wrong_keeper);
  EXPECT_GT(reported, scenes / 4);  // the goal is seen at all
}

// Scenes near each post of the yellow goal (x > 0): the robot `d` m from the post at angle
// `phi` (deg) about it, looking at it with its head panned by `off` (and the body by the rest),
// with or without a keeper in the mouth. `look(det, post, pose, at, off)` sees each scene's
// detections; each sighting is checked against the truth, and `scenes`/`reported`/`wrong`
// count them.
struct NearPostSweep {
  int scenes = 0, reported = 0, wrong = 0;
  template <typename Look>
  void run(Rig& rig, std::initializer_list<double> distances, std::initializer_list<double> angles,
           Look look) {
    for (double side : {-1.0, 1.0}) {
      const Landmark* post = nullptr;
      for (const Landmark& lm : rig.field.landmarks) {
        if (is_post(lm) && lm.position.x > 0 && lm.position.y * side > 0) post = &lm;
      }
      ASSERT_NE(post, nullptr);
      for (double d : distances) {
        for (double phi : angles) {
          const double a = phi * kDeg;
          const Vec2 at = post->position + d * Vec2{std::cos(a), side * -std::sin(a)};
          for (double off : {-0.3, 0.0, 0.3}) {
            for (bool keeper : {false, true}) {
              const double pan = 0.8 * off;
              const Pose2 pose{at.x, at.y, wrap_angle((post->position - at).angle() + off - pan)};
              std::vector<camera::SceneRobot> others;
              if (keeper) others.push_back({{0.95, 0.0, kPi}, Team::kYellow});
              const Detections det = rig.look(pose, pan, std::nullopt, others, 0.0, ++scenes);
              for (const auto& o : det.landmarks) {
                const Landmark& lm = rig.field.landmarks[static_cast<std::size_t>(o.landmark_id)];
                const Polar truth = polar_from(pose, lm.position);
                const bool ok =
                    std::abs(wrap_angle(o.bearing_rad - truth.bearing)) <= kBearingTolerance_rad &&
                    std::abs(o.range_m - truth.range) <= kRangeTolerance * truth.range;
                ++reported;
                wrong += !ok;
                EXPECT_TRUE(ok) << lm.name << " from " << at.x << "," << at.y << " off " << off
                                << ": range " << o.range_m << " bearing " << o.bearing_rad
                                << ", truth " << truth.range << " " << truth.bearing;
              }
              look(det, *post);
            }
          }
        }
      }
    }
  }
};

// Pinned beside a goal post, outside the mouth (where test 2's ball holders end up), the post
// is closer than the nearest carpet in view: its foot is below the image. Such a post was
// never seen at all, so the robot went on for seconds without a landmark in view. Now it is
// found where it is (its range from its width), also where the goal's floor parts it from the
// rest of its goal in the image (a blob of its own).
TEST(Detector, APostWhoseFootIsBelowTheImageIsFound) {
  Rig rig;
  NearPostSweep sweep;
  int found = 0;
  sweep.run(rig, {0.16, 0.19, 0.22}, {200.0, 215.0, 230.0},
            [&](const Detections& det, const Landmark& post) {
              bool seen = false;
              for (const auto& o : det.landmarks) seen = seen || o.landmark_id == post.id;
              found += seen;
            });
  std::printf("scenes %d, the near post found in %d, wrong sightings %d\n", sweep.scenes, found,
              sweep.wrong);
  EXPECT_GE(found, 0.8 * sweep.scenes);  // 0 before; 56 of 108 with the post's own blob ignored
}

// Closer still (0.10-0.15 m, in front of the post or just outside the mouth), the post is
// wholly below the image; what shows is the goal's back over the end wall, its corner beside
// the side wall's white outer face, its foot on the goal's floor. That corner was taken for
// the post with its foot in view: reported at the back's range (0.27 m for a post 0.12 m
// away; 4.5 % of test 2's sightings of that post from the corners). A post's foot is only as
// wide as a post at its range; the back's runs on along the goal.
TEST(Detector, TheGoalsBackCornerIsNotTakenForAPostBelowTheImage) {
  Rig rig;
  NearPostSweep sweep;
  sweep.run(rig, {0.10, 0.12, 0.14}, {175.0, 185.0, 195.0},
            [](const Detections&, const Landmark&) {});
  std::printf("scenes %d, sightings %d, wrong %d\n", sweep.scenes, sweep.reported, sweep.wrong);
  EXPECT_EQ(sweep.wrong, 0);  // 32 of 32 before
}

TEST(Detector, IgnoresImagesOfTheWrongSize) {
  Rig rig;
  Detections d;
  rig.detector.detect(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0, 110, 255)), 0.0, d);
  EXPECT_TRUE(d.landmarks.empty());
  EXPECT_TRUE(d.objects.empty());
}

}  // namespace
}  // namespace tacit::perception
