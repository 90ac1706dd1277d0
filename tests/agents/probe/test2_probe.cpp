// test2_probe: a DDS-free, in-process stand-in for `deploy/tacit eval` on test 2 (sim World +
// one AgentCore per robot, the lockstep bridge's tick order, teammates' poses from the
// previous tick), where each robot's landmarks and objects come from either the sim's
// ready-made detections or its rendered camera image through the agent's detector, chosen
// per robot and per channel. It measures what each robot's world model believes against the
// truth (pose, ball, opponents: missed, misplaced, ghosts), to tell which part of camera
// sensing costs test 2 its goals. A diagnostic, not a test: figures that count are the real
// eval's.
//
//   test2_probe --scenario deploy/scenarios/test2.yaml --episodes 100 --seed 1
//               [--camera-landmarks r1,r2,r3] [--camera-objects r1,r2,r3] [-v]

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "probe_support.hpp"
#include "tacit/agent/agent_core.hpp"
#include "tacit/perception/detector.hpp"
#include "tacit/sim/scenario.hpp"
#include "tacit/sim/stepper.hpp"

using namespace tacit;

namespace {

struct Tally {
  long ticks = 0;
  double pose_err = 0;
  long pose_far = 0;  // > 0.3 m
  long ball_ticks = 0, ball_unknown = 0, ball_far = 0;
  double ball_err = 0;
  long opp_ticks = 0, opp_missed = 0, opp_far = 0, ghost = 0, near_missed = 0, near_ticks = 0;
  long ghost_near = 0;  // a believed opponent within 0.5 m where no robot is (ghost in the way)
  // Ticks the avoid collision stop (nearest robot) or avoid object took control, and of
  // those the ones with no robot truly within 0.45 m (0.6 m for avoid object).
  long stop = 0, stop_false = 0, avoid = 0, avoid_false = 0;
  // Ghost beliefs: refreshed this period (a sighting placed there) or remembered; of the
  // fresh ones, those the truth's pose would have placed on a robot (own pose error) and
  // the rest (the sighting itself is wrong: perception).
  long ghost_fresh = 0, ghost_old = 0, ghost_fresh_pose = 0, ghost_fresh_perception = 0;
  void print(const char* who) const {
    std::printf(
        "%-4s ticks %7ld pose_err %.1f cm (>30cm %.3f) | ball unknown %.3f err %.1f cm (>30cm "
        "%.3f) | opp: missed %.3f misplaced(>0.3m) %.3f ghost %.3f ghost<0.5m %.4f | robot<0.6m "
        "missed %.3f (%ld ticks)\n",
        who, ticks, 100 * pose_err / ticks, double(pose_far) / ticks,
        double(ball_unknown) / std::max(1L, ball_ticks),
        100 * ball_err / std::max(1L, ball_ticks - ball_unknown),
        double(ball_far) / std::max(1L, ball_ticks - ball_unknown),
        double(opp_missed) / std::max(1L, opp_ticks), double(opp_far) / std::max(1L, opp_ticks),
        double(ghost) / std::max(1L, opp_ticks), double(ghost_near) / std::max(1L, opp_ticks),
        double(near_missed) / std::max(1L, near_ticks), near_ticks);
    std::printf(
        "     avoid_collision(robot) %.3f of ticks, %.3f of them no robot within 0.45 m | "
        "avoid_object %.3f, %.3f of them no robot within 0.6 m\n",
        double(stop) / ticks, double(stop_false) / std::max(1L, stop), double(avoid) / ticks,
        double(avoid_false) / std::max(1L, avoid));
    std::printf(
        "     ghost beliefs per tick: remembered %.3f fresh %.3f (own pose %.3f, the sighting "
        "%.3f)\n",
        double(ghost_old) / ticks, double(ghost_fresh) / ticks, double(ghost_fresh_pose) / ticks,
        double(ghost_fresh_perception) / ticks);
  }
};

std::set<std::string> split(const std::string& s) {
  std::set<std::string> out;
  std::size_t a = 0;
  while (a <= s.size()) {
    const std::size_t b = s.find(',', a);
    const std::string x = s.substr(a, b == std::string::npos ? std::string::npos : b - a);
    if (!x.empty()) out.insert(x);
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"test2_probe"};
  std::string scenario_path, cam_lm = "r1,r2,r3", cam_obj = "r1,r2,r3", old_det_ids;
  int episodes = 100, first = 0;
  long long seed = 1;
  bool verbose = false;
  app.add_option("--scenario", scenario_path)->required();
  app.add_option("--episodes", episodes);
  app.add_option("--first", first, "first episode index");
  app.add_option("--seed", seed);
  app.add_option("--camera-landmarks", cam_lm, "robots whose landmarks come from the camera");
  app.add_option("--camera-objects", cam_obj, "robots whose ball/robots come from the camera");
  app.add_option("--lenient-robot-rows", old_det_ids,
                 "robots whose detector takes robot stretches whole (robot_rows_must_fit off)");
  app.add_flag("-v", verbose);
  CLI11_PARSE(app, argc, argv);
  const std::set<std::string> lm_cam = split(cam_lm), obj_cam = split(cam_obj),
                              old_det = split(old_det_ids);

  const sim::Scenario scenario = sim::Scenario::load(scenario_path);
  sim::Stepper stepper(FieldModel::standard(), scenario, /*camera=*/true);
  const sim::World& world = stepper.world();
  const FieldModel field = perception::with_goal_posts(FieldModel::standard());
  const CameraModel cam = CameraModel::ers7();
  perception::Detector detector(
      field, cam, perception::ColourTable::load_file(perception::ColourTable::shipped()));
  perception::DetectorParams old_params;
  old_params.robot_rows_must_fit = false;
  perception::Detector old_detector(
      field, cam, perception::ColourTable::load_file(perception::ColourTable::shipped()),
      old_params);
  perception::Detections det;
  cv::Mat image;
  const std::size_t n = scenario.robots.size();
  probe::Cores cores = probe::make_cores(scenario, field);
  std::vector<Tally> tally(n);
  int dumped = 0;
  int goals = 0;
  for (int k = first; k < first + episodes; ++k) {
    const std::uint64_t es =
        sim::episode_seed(static_cast<std::uint64_t>(seed), static_cast<std::uint32_t>(k));
    stepper.reset_episode(es);
    probe::start_episode(cores, es);
    struct Shared {
      bool valid = false;
      world_model::Teammate mate;
      std::optional<world_model::BallBelief> ball;
    };
    std::vector<Shared> shared(n);
    sim::EpisodeOutcome outcome = sim::EpisodeOutcome::kRunning;
    while (outcome == sim::EpisodeOutcome::kRunning) {
      const double stamp = stepper.stamp_s();
      std::vector<Shared> next(n);
      outcome = stepper.step([&](std::size_t i, const sim::SensingFrame& f) {
        // The sim's detections, and for the channels that come from the camera its detector's.
        agent::Perception p = probe::to_perception(f, stamp);
        const std::string& id = scenario.robots[i].id;
        const bool cl = lm_cam.count(id) > 0, co = obj_cam.count(id) > 0;
        if (cl || co) {
          stepper.render(i, image);
          (old_det.count(id) ? old_detector : detector).detect(image, f.head_pan_rad, det);
        }
        if (cl) p.landmarks = det.landmarks;
        if (co) p.objects = det.objects;
        auto& core = *cores[i];
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i || !shared[j].valid || scenario.robots[j].team != scenario.robots[i].team)
            continue;
          core.world().update_teammate(shared[j].mate, shared[j].ball);
        }
        const arbiter::Decision d = core.step(p);
        const auto& wm = core.world();
        next[i].valid = true;
        next[i].mate.id = id;
        next[i].mate.pose = wm.self_pose();
        next[i].mate.position_sigma_m = wm.self_sigma_m();
        next[i].mate.has_ball = wm.holding_ball();
        next[i].mate.stamp_s = stamp;
        if (wm.ball())
          next[i].ball = world_model::BallBelief{wm.ball()->position, wm.ball()->stamp_s, false};

        // Belief against truth.
        Tally& t = tally[i];
        const Pose2 truth = world.robot_pose(i);
        double nearest_robot = 1e9;
        for (std::size_t j = 0; j < n; ++j)
          if (j != i)
            nearest_robot =
                std::min(nearest_robot, (world.robot_pose(j).position() - truth.position()).norm());
        for (std::size_t a = 0; a < d.activation_count; ++a) {
          const std::string name(d.activations[a].name);
          const std::string obj(d.activations[a].bound_object);
          if (name == "avoid_collision" && obj == "nearest_robot") {
            ++t.stop;
            t.stop_false += nearest_robot > 0.45;
          }
          if (name == "avoid_object") {
            ++t.avoid;
            t.avoid_false += nearest_robot > 0.6;
          }
        }
        ++t.ticks;
        const double pe = (truth.position() - wm.self_pose().position()).norm();
        t.pose_err += pe;
        t.pose_far += pe > 0.3;
        if (!f.holding_ball) {
          ++t.ball_ticks;
          if (!wm.ball()) {
            ++t.ball_unknown;
          } else {
            const double be = (wm.ball()->position - world.ball_position()).norm();
            t.ball_err += be;
            t.ball_far += be > 0.3;
          }
        }
        // Opponents: each true opponent, the nearest belief (field frame); each belief, the
        // nearest true robot of any team.
        for (std::size_t j = 0; j < n; ++j) {
          if (scenario.robots[j].team == scenario.robots[i].team) continue;
          ++t.opp_ticks;
          const Vec2 o = world.robot_pose(j).position();
          double best = 1e9;
          for (const auto& b : wm.opponents()) best = std::min(best, (b.position - o).norm());
          if (best > 1e8)
            ++t.opp_missed;
          else if (best > 0.3)
            ++t.opp_far;
          if ((o - truth.position()).norm() < 0.6) {
            ++t.near_ticks;
            if (best > 0.3) ++t.near_missed;
          }
        }
        bool ghost = false, ghost_near = false;
        for (const auto& b : wm.opponents()) {
          double best = 1e9;
          for (std::size_t j = 0; j < n; ++j)
            if (j != i) best = std::min(best, (b.position - world.robot_pose(j).position()).norm());
          if (best > 0.35) {
            ghost = true;
            if (b.stamp_s >= stamp) {
              ++t.ghost_fresh;
              const Vec2 seen = truth.to_world(wm.self_pose().to_local(b.position));
              double best_seen = 1e9;
              for (std::size_t j = 0; j < n; ++j)
                if (j != i)
                  best_seen = std::min(best_seen, (seen - world.robot_pose(j).position()).norm());
              ++(best_seen < 0.35 ? t.ghost_fresh_pose : t.ghost_fresh_perception);
              if (verbose && best_seen >= 0.35) {
                const Polar sp = polar_from(truth, seen);
                std::printf("  ep %d t=%.1f %s pan %.2f false sighting r %.2f b %.2f;", k, stamp,
                            id.c_str(), f.head_pan_rad, sp.range, sp.bearing);
                for (std::size_t j = 0; j < n; ++j) {
                  if (j == i) continue;
                  const Polar q = polar_from(truth, world.robot_pose(j).position());
                  std::printf(" %s r %.2f b %.2f th %.0f;", scenario.robots[j].id.c_str(), q.range,
                              q.bearing,
                              wrap_angle(world.robot_pose(j).theta - truth.theta) * 57.3);
                }
                const Polar bq = polar_from(truth, world.ball_position());
                std::printf(" ball r %.2f b %.2f holder %d\n", bq.range, bq.bearing,
                            world.ball_holder());
                if (dumped < 12 && !image.empty() && (lm_cam.count(id) || obj_cam.count(id))) {
                  const std::string path = "/tmp/camera/ghost_" + std::to_string(dumped++) + ".ppm";
                  if (std::FILE* out = std::fopen(path.c_str(), "wb")) {
                    std::fprintf(out, "P6 %d %d 255\n", image.cols, image.rows);
                    for (int v = 0; v < image.rows; ++v)
                      for (int u = 0; u < image.cols; ++u) {
                        const auto px = image.at<cv::Vec3b>(v, u);
                        const unsigned char rgb[3] = {px[2], px[1], px[0]};
                        std::fwrite(rgb, 1, 3, out);
                      }
                    std::fclose(out);
                  }
                  std::printf("    %s:", path.c_str());
                  for (const auto& sg : det.sightings)
                    if (sg.kind == perception::Sighting::Kind::kRobot)
                      std::printf(" robot team %d box(%d,%d %dx%d) r %.2f b %.2f;", int(sg.team),
                                  sg.box.x, sg.box.y, sg.box.width, sg.box.height, sg.range_m,
                                  sg.bearing_rad);
                  std::printf("\n");
                }
              }
            } else {
              ++t.ghost_old;
            }
            if ((b.position - wm.self_pose().position()).norm() < 0.5) ghost_near = true;
          }
        }
        t.ghost += ghost;
        t.ghost_near += ghost_near;
        if (verbose && ghost_near) {
          std::printf("  ep %d t=%.1f %s ghost near: self(%.2f,%.2f) est(%.2f,%.2f)", k, stamp,
                      id.c_str(), truth.x, truth.y, wm.self_pose().x, wm.self_pose().y);
          for (const auto& b : wm.opponents())
            std::printf(" opp(%.2f,%.2f age %.1f)", b.position.x, b.position.y, stamp - b.stamp_s);
          for (std::size_t j = 0; j < n; ++j)
            if (j != i)
              std::printf(" %s(%.2f,%.2f)", scenario.robots[j].id.c_str(), world.robot_pose(j).x,
                          world.robot_pose(j).y);
          std::printf("\n");
        }
        return probe::to_command(d);
      });
      shared = next;
    }
    goals += outcome == sim::EpisodeOutcome::kGoalFor;
    if (verbose)
      std::printf("episode %d: %s t=%.1f\n", k,
                  outcome == sim::EpisodeOutcome::kGoalFor ? "goal" : "no goal",
                  world.episode_time_s());
  }
  std::printf("camera landmarks {%s} objects {%s}: goals %d/%d = %.3f\n", cam_lm.c_str(),
              cam_obj.c_str(), goals, episodes, double(goals) / episodes);
  for (std::size_t i = 0; i < n; ++i) tally[i].print(scenario.robots[i].id.c_str());
  return 0;
}
