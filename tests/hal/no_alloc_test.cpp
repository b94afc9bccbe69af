// "Time-critical paths allocate nothing per tick in steady state": the arm's dynamics that the
// torque-collision process evaluates every tick (thesis §4.7.1) count no operator new.
#include <gtest/gtest.h>

#include "hal/kinematics.hpp"
#include "hal/snapshot_body.hpp"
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

// An embedding controller's cycle (hal/snapshot_body.hpp): feeding a snapshot with a new camera
// frame, the host processes' sense and actuate, reading the commands.
TEST(NoAlloc, AControllerCycleThroughTheSnapshotBodyAllocatesNothing) {
  const RobotModel model = RobotModel::load(std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf");
  SnapshotBody body(model, {});
  SensorSnapshot s = sized_snapshot(model);
  s.frame.width = 320;
  s.frame.height = 240;
  s.frame.rgb.assign(320 * 240 * 3, 128);
  auto cycle = [&](Tick t) {
    s.frame.taken = t;
    s.arm.q[0] = 0.001 * static_cast<double>(t);
    body.feed(s);
    body.sense(t);
    body.actuate(t);
    return body.commands().arm.target[0];
  };
  cycle(0);  // the first cycle sizes the buffers
  const std::size_t before = g_allocations;
  double sum = 0;
  for (Tick t = 1; t <= 100; ++t) sum += cycle(t);
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_EQ(body.robot().camera.frame(99)->taken, 100);
  EXPECT_EQ(sum, 0.0);  // the arm holds its first reading
}

}  // namespace
}  // namespace osm::hal
