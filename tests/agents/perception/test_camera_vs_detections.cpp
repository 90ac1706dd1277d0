// The camera pipeline (the sim's renderer + the agent's detector) against the sim's
// ready-made detections model (sim_bridge/physics/tacit/sim/world.cpp, World::sense): for
// seeded scenes like those of a game, what the detections model would report (in range, in
// the horizontal field of view, not hidden behind a robot; before its detection probability)
// and what the camera reports. Ball, robot (with team) and landmark recall, false positives
// and range/bearing errors, by scene kind and range; printed, and held to what the
// detections model gives (its recall 0.9, range noise 5 %, bearing noise 2 deg). The camera
// also reports goal posts by themselves (the model has none): counted with their goal.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tacit/camera/renderer.hpp"
#include "tacit/perception/detector.hpp"

namespace tacit::perception {
namespace {

constexpr double kDeg = kPi / 180.0;
// The detections model's geometry (sim/scenario.hpp RobotSpec, world.cpp).
constexpr double kFov_rad = 0.993;
constexpr double kMaxRange_m = 3.0;
constexpr double kOccluder_m = 0.09;
constexpr double kHoldDistance_m = 0.19;  // the ball at a holder's nose (world_model.cpp)
constexpr double kPanAmplitude_rad = 69 * kDeg;
constexpr double kPanPeriod_s = 2.0;

enum class SceneKind { kOpen, kHeld, kBeside, kPair, kCount };
const char* kind_name(SceneKind k) {
  switch (k) {
    case SceneKind::kOpen:
      return "open";
    case SceneKind::kHeld:
      return "held";
    case SceneKind::kBeside:
      return "beside";
    case SceneKind::kPair:
      return "pair";
    default:
      return "?";
  }
}

struct Counts {
  int expected = 0, found = 0, wrong_team = 0, false_pos = 0;
  int partly = 0;  // robots: seen but not by the model (centre out of view, or hidden)
  double range_err = 0, bearing_err = 0;  // sums of |relative range error|, |bearing error|
  void add_found(double rel_range, double bearing) {
    ++found;
    range_err += std::abs(rel_range);
    bearing_err += std::abs(bearing);
  }
  double recall() const { return expected ? static_cast<double>(found) / expected : 1.0; }
};

struct Stats {
  // [kind][range bin]
  static constexpr int kBins = 4;
  Counts ball[4][kBins], robot[4][kBins], beacon[4][kBins], goal[4][kBins];
  // A goal the model sees, and the camera reports it or one of its posts (with_goal_posts;
  // the errors are the post's, against the post); and the posts by themselves (expected: in
  // range and view, as the model would take them).
  Counts goal_or_post[4][kBins], post[4][kBins];
  static int bin(double r) { return r < 0.5 ? 0 : r < 1.0 ? 1 : r < 2.0 ? 2 : 3; }
};

struct Rig {
  Rig()
      : field(FieldModel::standard()),
        seen_field(with_goal_posts(field)),
        cam(CameraModel::ers7()),
        renderer(field, cam, camera::CameraNoise{}),
        detector(seen_field, cam, ColourTable::load_file(ColourTable::shipped())) {}
  FieldModel field;
  FieldModel seen_field;  // the field and the goals' posts: what the detector reports
  CameraModel cam;
  camera::CameraRenderer renderer;
  Detector detector;
  cv::Mat image;
};

struct Scene {
  Pose2 viewer;
  double pan = 0, yaw_rate = 0;
  std::vector<camera::SceneRobot> others;
  std::optional<Vec2> ball;
};

bool occluded(Vec2 from, Vec2 to, const std::vector<camera::SceneRobot>& others, int skip) {
  const Vec2 d = to - from;
  const double len2 = d.x * d.x + d.y * d.y;
  for (int k = 0; k < static_cast<int>(others.size()); ++k) {
    if (k == skip) continue;
    const Vec2 c = others[static_cast<std::size_t>(k)].pose.position();
    const double t = ((c.x - from.x) * d.x + (c.y - from.y) * d.y) / len2;
    if (t <= 0 || t >= 1) continue;
    if ((c - (from + t * d)).norm() < kOccluder_m) return true;
  }
  return false;
}

// In view for the detections model (before its detection probability).
bool model_sees(const Scene& s, Vec2 target, int skip, Polar& p) {
  p = polar_from(s.viewer, target);
  if (p.range > kMaxRange_m) return false;
  if (std::abs(wrap_angle(p.bearing - s.pan)) > 0.5 * kFov_rad) return false;
  return !occluded(s.viewer.position(), target, s.others, skip);
}

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  Vec2 on_field(double margin) {
    return {uni(-1 + margin, 1 - margin), uni(-0.75 + margin, 0.75 - margin)};
  }
  bool inside(Vec2 p, double margin) const {
    return std::abs(p.x) <= 1 - margin && std::abs(p.y) <= 0.75 - margin;
  }
  bool apart(const Scene& s, Vec2 p, double d) const {
    if ((p - s.viewer.position()).norm() < d) return false;
    for (const auto& o : s.others)
      if ((p - o.pose.position()).norm() < d) return false;
    return true;
  }
  // A point in the viewer's field of view, `r` away.
  Vec2 in_view(const Scene& s, double r) {
    const double b = s.viewer.theta + s.pan + uni(-0.45, 0.45) * kFov_rad;
    return s.viewer.position() + Vec2{r * std::cos(b), r * std::sin(b)};
  }
  Scene make(SceneKind kind) {
    for (;;) {
      Scene s;
      s.viewer = {0, 0, uni(-kPi, kPi)};
      const Vec2 v = on_field(0.12);
      s.viewer.x = v.x, s.viewer.y = v.y;
      const double t = uni(0, kPanPeriod_s);
      const double w = 2 * kPi / kPanPeriod_s;
      s.pan = kPanAmplitude_rad * std::sin(w * t);
      s.yaw_rate = kPanAmplitude_rad * w * std::cos(w * t);
      auto robot = [&](Vec2 p) {
        s.others.push_back(
            {{p.x, p.y, uni(-kPi, kPi)}, uni(0, 1) < 0.5 ? Team::kBlue : Team::kYellow});
      };
      bool ok = true;
      if (kind == SceneKind::kOpen) {
        for (int k = 0; k < 2; ++k) {
          const Vec2 p = on_field(0.12);
          if (apart(s, p, 0.25)) robot(p);
        }
        const Vec2 b = on_field(0.05);
        if (apart(s, b, 0.15)) s.ball = b;
      } else if (kind == SceneKind::kHeld || kind == SceneKind::kBeside) {
        const Vec2 p = in_view(s, uni(0.35, 2.2));
        ok = inside(p, 0.12) && apart(s, p, 0.3);
        if (ok) robot(p);
        if (ok) {
          const Pose2& o = s.others.back().pose;
          const Vec2 b =
              kind == SceneKind::kHeld
                  ? o.to_world({kHoldDistance_m, 0})
                  : o.to_world({uni(-0.1, 0.1), (uni(0, 1) < 0.5 ? -1 : 1) * uni(0.15, 0.3)});
          ok = inside(b, 0.04) && (b - s.viewer.position()).norm() > 0.2;
          s.ball = b;
        }
      } else {  // two robots close together
        const Vec2 p = in_view(s, uni(0.4, 2.2));
        const double a = uni(-kPi, kPi), d = uni(0.22, 0.45);
        const Vec2 q = p + Vec2{d * std::cos(a), d * std::sin(a)};
        ok = inside(p, 0.12) && inside(q, 0.12) && apart(s, p, 0.3) && apart(s, q, 0.3);
        if (ok) robot(p), robot(q);
        const Vec2 b = on_field(0.05);
        if (ok && apart(s, b, 0.15)) s.ball = b;
      }
      if (ok) return s;
    }
  }

 private:
  std::mt19937_64 rng_;
};

void compare(Rig& rig, const Scene& s, SceneKind kind, std::uint64_t frame, Stats& st) {
  camera::CameraScene cs;
  cs.viewer = s.viewer;
  cs.head_pan_rad = s.pan;
  cs.yaw_rate_radps = s.yaw_rate;
  cs.others = s.others;
  cs.ball = s.ball;
  cs.frame_seed = frame;
  rig.renderer.render(cs, rig.image);
  Detections d;
  rig.detector.detect(rig.image, s.pan, d);
  const int k = static_cast<int>(kind);

  // The ball.
  const world_model::ObjectSighting* seen_ball = nullptr;
  for (const auto& o : d.objects)
    if (o.is_ball) seen_ball = &o;
  Polar p;
  if (s.ball && model_sees(s, *s.ball, -1, p)) {
    Counts& c = st.ball[k][Stats::bin(p.range)];
    ++c.expected;
    if (seen_ball)
      c.add_found(seen_ball->range_m / p.range - 1, wrap_angle(seen_ball->bearing_rad - p.bearing));
  } else if (seen_ball) {
    const double r = s.ball ? polar_from(s.viewer, *s.ball).range : seen_ball->range_m;
    ++st.ball[k][Stats::bin(r)].false_pos;
  }

  // Robots: each one the model sees, matched to the nearest camera sighting (field frame).
  std::vector<bool> used(d.objects.size(), false);
  for (int j = 0; j < static_cast<int>(s.others.size()); ++j) {
    const auto& o = s.others[static_cast<std::size_t>(j)];
    if (!model_sees(s, o.pose.position(), j, p)) continue;
    Counts& c = st.robot[k][Stats::bin(p.range)];
    ++c.expected;
    int best = -1;
    double best_d = 0.25 + 0.1 * p.range;
    for (std::size_t i = 0; i < d.objects.size(); ++i) {
      const auto& x = d.objects[i];
      if (x.is_ball || used[i]) continue;
      const Vec2 w = s.viewer.to_world(
          {x.range_m * std::cos(x.bearing_rad), x.range_m * std::sin(x.bearing_rad)});
      const double e = (w - o.pose.position()).norm();
      if (e < best_d) best_d = e, best = static_cast<int>(i);
    }
    if (best < 0) continue;
    used[static_cast<std::size_t>(best)] = true;
    const auto& x = d.objects[static_cast<std::size_t>(best)];
    c.add_found(x.range_m / p.range - 1, wrap_angle(x.bearing_rad - p.bearing));
    c.wrong_team += x.team != o.team;
  }
  // Unmatched: a robot the model does not see (its centre just out of view, or behind a
  // robot but for an edge), else invented.
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    const auto& x = d.objects[i];
    if (x.is_ball || used[i]) continue;
    const Vec2 w = s.viewer.to_world(
        {x.range_m * std::cos(x.bearing_rad), x.range_m * std::sin(x.bearing_rad)});
    bool partly = false;
    for (const auto& o : s.others) {
      partly = partly || ((w - o.pose.position()).norm() < 0.25 + 0.1 * x.range_m &&
                          !model_sees(s, o.pose.position(), -1, p));
    }
    Counts& c = st.robot[k][Stats::bin(x.range_m)];
    ++(partly ? c.partly : c.false_pos);
  }

  // Landmarks: by id.
  for (const Landmark& lm : rig.field.landmarks) {
    const bool expected = model_sees(s, lm.position, -1, p);
    const localization::LandmarkObservation* seen = nullptr;
    for (const auto& l : d.landmarks)
      if (l.landmark_id == lm.id) seen = &l;
    if (expected) {
      const bool goal = lm.name.rfind("goal_", 0) == 0;
      Counts& c = (goal ? st.goal : st.beacon)[k][Stats::bin(p.range)];
      ++c.expected;
      if (seen) c.add_found(seen->range_m / p.range - 1, wrap_angle(seen->bearing_rad - p.bearing));
    } else if (seen) {
      const bool goal = lm.name.rfind("goal_", 0) == 0;
      ++(goal ? st.goal : st.beacon)[k][Stats::bin(polar_from(s.viewer, lm.position).range)]
            .false_pos;
    }
  }
  // Goal posts.
  for (const Landmark& lm : rig.seen_field.landmarks) {
    if (lm.name.rfind("post_", 0) != 0) continue;
    const localization::LandmarkObservation* seen = nullptr;
    for (const auto& l : d.landmarks)
      if (l.landmark_id == lm.id) seen = &l;
    if (model_sees(s, lm.position, -1, p)) {
      Counts& c = st.post[k][Stats::bin(p.range)];
      ++c.expected;
      if (seen) c.add_found(seen->range_m / p.range - 1, wrap_angle(seen->bearing_rad - p.bearing));
    } else if (seen) {
      ++st.post[k][Stats::bin(polar_from(s.viewer, lm.position).range)].false_pos;
    }
  }
  for (const Landmark& goal : rig.field.landmarks) {
    if (goal.name.rfind("goal_", 0) != 0 || !model_sees(s, goal.position, -1, p)) continue;
    Counts& c = st.goal_or_post[k][Stats::bin(p.range)];
    ++c.expected;
    bool found = false;
    for (const auto& l : d.landmarks) {
      const Landmark& lm = rig.seen_field.landmarks[static_cast<std::size_t>(l.landmark_id)];
      if (found || lm.top_colour != goal.top_colour) continue;
      if (lm.id == goal.id || lm.name.rfind("post_", 0) == 0) {
        const Polar t = polar_from(s.viewer, lm.position);
        c.add_found(l.range_m / t.range - 1, wrap_angle(l.bearing_rad - t.bearing));
        found = true;
      }
    }
  }
}

void print(const char* what, const Counts (&c)[4][Stats::kBins]) {
  static const char* bins[] = {"<0.5", "0.5-1", "1-2", "2-3"};
  for (int k = 0; k < static_cast<int>(SceneKind::kCount); ++k) {
    for (int b = 0; b < Stats::kBins; ++b) {
      const Counts& x = c[k][b];
      if (!x.expected && !x.false_pos && !x.partly) continue;
      std::printf(
          "%-9s %-7s %-6s expected %5d recall %.3f wrong_team %4d false_pos %4d partly %4d |dr/r| "
          "%.3f |db| "
          "%.2f deg\n",
          what, kind_name(static_cast<SceneKind>(k)), bins[b], x.expected, x.recall(), x.wrong_team,
          x.false_pos, x.partly, x.found ? x.range_err / x.found : 0.0,
          x.found ? x.bearing_err / x.found / kDeg : 0.0);
    }
  }
}

Counts sum(const Counts (&c)[4][Stats::kBins], SceneKind kind) {
  Counts t;
  for (const Counts& x : c[static_cast<int>(kind)]) {
    t.expected += x.expected, t.found += x.found, t.wrong_team += x.wrong_team;
    t.false_pos += x.false_pos, t.partly += x.partly, t.range_err += x.range_err,
        t.bearing_err += x.bearing_err;
  }
  return t;
}

// 600 scenes of each kind: open (up to two robots and the ball anywhere), held (a robot in
// view with the ball at its nose), beside (the ball 0.15-0.3 m to a robot's side), pair (two
// robots 0.22-0.45 m apart in view). The head pans as in a game (+-69 deg over 2 s), so the
// image is smeared by the pan rate; default pixel noise.
class CameraVsDetections : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Rig rig;
    Generator gen(1);
    std::uint64_t frame = 0;
    for (int n = 0; n < 600; ++n) {
      for (int k = 0; k < static_cast<int>(SceneKind::kCount); ++k) {
        const auto kind = static_cast<SceneKind>(k);
        compare(rig, gen.make(kind), kind, ++frame, stats_);
      }
    }
    print("ball", stats_.ball);
    print("robot", stats_.robot);
    print("beacon", stats_.beacon);
    print("goal", stats_.goal);
    print("goal|post", stats_.goal_or_post);
    print("post", stats_.post);
  }
  static Stats stats_;
};
Stats CameraVsDetections::stats_;

// The detections model reports 90 % of what is in view; the camera must do at least as well.
constexpr double kMinRecall = 0.9;

TEST_F(CameraVsDetections, SeesTheBallAsOftenAsTheModel) {
  for (SceneKind kind : {SceneKind::kOpen, SceneKind::kHeld, SceneKind::kBeside}) {
    const Counts c = sum(stats_.ball, kind);
    SCOPED_TRACE(kind_name(kind));
    ASSERT_GT(c.expected, 50);
    EXPECT_GE(c.recall(), kMinRecall);
    EXPECT_LE(c.range_err / c.found, 0.05);  // the model: 5 % (1 sigma)
    EXPECT_LE(c.bearing_err / c.found, 2 * kDeg);
  }
}

TEST_F(CameraVsDetections, TellsRobotsCloseTogetherApartWithTheirTeams) {
  for (SceneKind kind :
       {SceneKind::kOpen, SceneKind::kHeld, SceneKind::kBeside, SceneKind::kPair}) {
    const Counts c = sum(stats_.robot, kind);
    SCOPED_TRACE(kind_name(kind));
    ASSERT_GT(c.expected, 100);
    EXPECT_GE(c.recall(), 0.95);
    EXPECT_LE(c.wrong_team, 0.01 * c.found);
    EXPECT_LE(c.range_err / c.found, 0.08);
    EXPECT_LE(c.bearing_err / c.found, 2 * kDeg);
    EXPECT_LE(c.false_pos, 0.05 * c.expected);  // invented, or one robot split in two
  }
}

// A goal the model sees, the camera reports as the goal or as one of its posts (the posts
// alone: the goal's other post out of view, or the goal too near): recall was 0.10 / 0.40 /
// 0.55 at < 0.5 / 0.5-1 / 1-2 m with the goal only. Nothing invented; each post as accurate as
// the model's sightings.
TEST_F(CameraVsDetections, SeesAGoalOrOneOfItsPosts) {
  const Counts c = sum(stats_.goal_or_post, SceneKind::kOpen);
  ASSERT_GT(c.expected, 100);
  EXPECT_GE(c.recall(), 0.85);
  EXPECT_LE(c.range_err / c.found, 0.05);
  EXPECT_LE(c.bearing_err / c.found, 2 * kDeg);
  for (SceneKind kind :
       {SceneKind::kOpen, SceneKind::kHeld, SceneKind::kBeside, SceneKind::kPair}) {
    const Counts p = sum(stats_.post, kind);
    SCOPED_TRACE(kind_name(kind));
    ASSERT_GT(p.found, 50);
    EXPECT_LE(p.range_err / p.found, 0.05);
    EXPECT_LE(p.bearing_err / p.found, 1 * kDeg);
    EXPECT_LE(p.false_pos, 0.01 * p.expected);
  }
}

}  // namespace
}  // namespace tacit::perception
