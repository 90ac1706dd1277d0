// Camera figures: the cost of one frame (render in the sim + detect in the agent, one robot)
// and the particle filter's steady-state accuracy on what the camera sees.
// Targets: camera.render_detect_us <= 1000, pf.camera.error_cm_mean < 5,
// pf.camera.heading_error_deg_mean < 3.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "camera_eye.hpp"
#include "sim_robot.hpp"

namespace tacit::perception {
namespace {

using Clock = std::chrono::steady_clock;

// A busy frame: three other robots and the ball on the field, the head sweeping (blur).
void BM_camera_render_detect(benchmark::State& state) {
  const FieldModel field = FieldModel::standard();
  const CameraModel cam = CameraModel::ers7();
  camera::CameraRenderer renderer(field, cam);
  Detector detector(with_goal_posts(field), cam, ColourTable::load_file(ColourTable::shipped()));
  localization::sim::SimRobot robot(field, localization::sim::SimRobotConfig{});
  struct Frame {
    Pose2 pose;
    double pan;
  };
  std::vector<Frame> frames;
  for (int k = 0; k < 600; ++k) {
    robot.step();
    frames.push_back({robot.pose(), robot.head_pan()});
  }
  const std::vector<camera::SceneRobot> others = {{{0.5, 0.3, 1.0}, Team::kBlue},
                                                  {{-0.4, -0.2, 0.0}, Team::kYellow},
                                                  {{0.2, -0.5, 2.0}, Team::kYellow}};
  cv::Mat image;
  Detections d;
  std::size_t next = 0, seen = 0;
  double render_us = 0, detect_us = 0;
  for (auto _ : state) {
    const Frame& f = frames[next];
    camera::CameraScene scene;
    scene.viewer = f.pose;
    scene.head_pan_rad = f.pan;
    scene.yaw_rate_radps = 2.0;
    scene.others = others;
    scene.ball = Vec2{0.1, 0.1};
    scene.frame_seed = next;
    const auto t0 = Clock::now();
    renderer.render(scene, image);
    const auto t1 = Clock::now();
    detector.detect(image, f.pan, d);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(d.landmarks.data());
    render_us += std::chrono::duration<double, std::micro>(t1 - t0).count();
    detect_us += std::chrono::duration<double, std::micro>(t2 - t1).count();
    seen += d.landmarks.size() + d.objects.size();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
    next = (next + 1) % frames.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["camera.render_detect_us"] = (render_us + detect_us) / n;
  state.counters["camera.render_us"] = render_us / n;
  state.counters["camera.detect_us"] = detect_us / n;
  state.counters["sightings_per_frame"] = static_cast<double>(seen) / n;
}
BENCHMARK(BM_camera_render_detect)->UseManualTime()->Unit(benchmark::kMicrosecond);

// As bench_particle_filter's BM_pf_accuracy (5 s to converge from a uniform cloud, then 120 s
// of walking, default params, 5 seeds), the sightings from rendered images.
void BM_pf_camera_accuracy(benchmark::State& state) {
  constexpr int kSeeds = 5;
  constexpr int kConvergeSteps = 50;
  constexpr int kMeasureSteps = 1200;
  const FieldModel field = FieldModel::standard();
  localization::sim::AccuracyTally tally;
  double sightings = 0;
  for (auto _ : state) {
    tally.clear();
    sightings = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      localization::sim::SimRobotConfig rc;
      rc.seed = 1000 + static_cast<std::uint64_t>(seed);
      localization::sim::SimRobot robot(field, rc);
      localization::ParticleFilterParams params;
      params.seed = 1 + static_cast<std::uint64_t>(seed);
      localization::ParticleFilter pf(with_goal_posts(field), params);
      pf.reset_uniform();
      CameraEye eye(field);
      std::uint64_t frame = 0;
      for (int k = 0; k < kConvergeSteps + kMeasureSteps; ++k) {
        const CameraStep s = step_with_camera(robot, eye, rc.control_period_s, frame);
        pf.predict(s.odometry);
        pf.correct(s.observations);
        if (k < kConvergeSteps) continue;
        tally.add(pf.estimate().pose, robot.pose());
        sightings += static_cast<double>(s.observations.size());
      }
    }
  }
  state.counters["pf.camera.error_cm_mean"] = tally.error_cm_mean();
  state.counters["pf.camera.heading_error_deg_mean"] = tally.heading_error_deg_mean();
  state.counters["pf.camera.error_cm_p95"] = tally.error_cm_p95();
  state.counters["landmarks_per_frame"] = sightings / static_cast<double>(tally.count());
}
BENCHMARK(BM_pf_camera_accuracy)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tacit::perception

BENCHMARK_MAIN();
