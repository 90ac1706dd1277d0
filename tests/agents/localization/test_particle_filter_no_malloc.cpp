// Built with EIGEN_RUNTIME_NO_MALLOC (see CMakeLists.txt): any Eigen heap allocation while
// allocation is switched off aborts, so these tests fail if predict, correct or estimate
// allocate.

#include <gtest/gtest.h>

#include <vector>

#include "sim_robot.hpp"
#include "tacit/localization/particle_filter.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be built with EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace tacit::localization {
namespace {

// Switches Eigen's allocations off for a scope.
class NoEigenMalloc {
 public:
  NoEigenMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoEigenMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
  NoEigenMalloc(const NoEigenMalloc&) = delete;
  NoEigenMalloc& operator=(const NoEigenMalloc&) = delete;
};

TEST(ParticleFilterNoMallocDeathTest, GuardCatchesAnAllocation) {
  // Proves the check is live in this build (asserts on, macro seen by Eigen).
  EXPECT_DEATH(
      {
        NoEigenMalloc guard;
        Eigen::ArrayXf a(1000);
        a.setZero();
      },
      "heap allocation is forbidden");
}

TEST(ParticleFilterNoMalloc, UpdateAndEstimateDoNotAllocate) {
  const FieldModel field = FieldModel::standard();
  sim::SimRobot robot(field, sim::SimRobotConfig{});
  ParticleFilter pf(field, ParticleFilterParams{});
  pf.reset_uniform();
  // Includes a kidnap, so injection and resampling run too.
  for (int k = 0; k < 300; ++k) {
    if (k == 150) robot.teleport({-robot.pose().x, -robot.pose().y, robot.pose().theta});
    const sim::SimStep s = robot.step();  // the sim allocates; the filter must not
    PoseEstimateWithCovariance e;
    {
      NoEigenMalloc guard;
      pf.predict(s.odometry);
      pf.correct(s.observations);
      e = pf.estimate();
    }
    ASSERT_TRUE(e.covariance.allFinite());
  }
  NoEigenMalloc guard;
  pf.reset_around({0.1, 0.2, 0.3}, 0.05, 0.05);
  pf.reset_uniform();
}

TEST(ParticleFilterNoMalloc, SlippingOdometryDoesNotAllocate) {
  const FieldModel field = FieldModel::standard();
  sim::SimRobot robot(field, sim::SimRobotConfig{});
  ParticleFilterParams params;
  params.odom_slip_fraction = 0.5;
  params.odom_slip_min_scale = -1.0;
  ParticleFilter pf(field, params);
  pf.reset_uniform();
  for (int k = 0; k < 100; ++k) {
    const sim::SimStep s = robot.step();
    NoEigenMalloc guard;
    pf.predict(s.odometry);
    pf.correct(s.observations);
    ASSERT_TRUE(pf.estimate().covariance.allFinite());
  }
}

}  // namespace
}  // namespace tacit::localization
