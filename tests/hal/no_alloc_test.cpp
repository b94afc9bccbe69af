// "Time-critical paths allocate nothing per tick in steady state": the arm's dynamics that the
// torque-collision process evaluates every tick (thesis §4.7.1) count no operator new.
#include <gtest/gtest.h>

#include "hal/kinematics.hpp"
#include "tests/counting_new.hpp"

namespace osm::hal {
namespace {

TEST(NoAlloc, JointTorquesAllocateNothing) {
  const Chain arm = RobotModel::load(std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf")
                        .chain("torso", "tool");
  const std::vector<double> q = {0.3, -0.4, 1.1, 0.2, 0.7, -0.5};
  const std::vector<double> qdd = {0.1, 0.2, -0.3, 0.0, 0.5, 1.0};
  const std::size_t before = g_allocations;
  double sum = 0;
  for (int i = 0; i < 100; ++i) sum += arm.joint_torques(q, qdd).sum();
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_NE(sum, 0.0);
  // And the counter does count: the frames come back in a vector.
  EXPECT_FALSE(arm.frames(q).empty());
  EXPECT_GT(g_allocations - before, 0u);
}

}  // namespace
}  // namespace osm::hal
