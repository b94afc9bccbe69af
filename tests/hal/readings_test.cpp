// Issue 10: the host processes' guard against faulty joint readings — a joint reading NaN keeps
// its last good value and, kept up, fails the arm's motion naming the joint.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hal/arm.hpp"
#include "hal/joint_reading.hpp"

namespace osm::hal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Joints that report what the test sets and remember the last command.
struct ScriptedJoints : JointDevice {
  std::vector<double> q, target;
  explicit ScriptedJoints(std::size_t n) : q(n, 0.1), target(n, 0) {}
  std::size_t size() const override { return q.size(); }
  void read(std::span<double> pq, std::span<double> pqd, std::span<double> ptau) const override {
    for (std::size_t i = 0; i < q.size(); ++i) pq[i] = q[i], pqd[i] = 0, ptau[i] = 0;
  }
  void command(std::span<const double> t, std::span<const double>) override {
    target.assign(t.begin(), t.end());
  }
};

TEST(JointReadingTest, ANaNKeepsTheLastGoodValueAndIsReportedAfterTheTimeout) {
  ScriptedJoints device(2);
  JointReading reading(2, 3);
  std::vector<double> q(2), qd(2), tau(2);
  EXPECT_FALSE(reading.read(device, q, qd, tau));
  EXPECT_TRUE(reading.all_good());
  device.q[1] = kNaN;
  EXPECT_FALSE(reading.read(device, q, qd, tau));
  EXPECT_FALSE(reading.all_good());
  EXPECT_DOUBLE_EQ(q[1], 0.1) << "the last good reading";
  EXPECT_FALSE(reading.read(device, q, qd, tau));
  EXPECT_EQ(reading.read(device, q, qd, tau), std::optional<std::size_t>(1)) << "third bad one";
  device.q[1] = 0.4;
  EXPECT_FALSE(reading.read(device, q, qd, tau));
  EXPECT_TRUE(reading.all_good());
  EXPECT_DOUBLE_EQ(q[1], 0.4);
}

TEST(JointReadingTest, TheArmHoldsAndFailsItsMotionNamingTheJointThatReadsNothing) {
  const RobotModel model = RobotModel::load(OSM_SOURCE_DIR "/sim/models/trisk.urdf");
  const Chain chain = model.chain("torso", "tool");
  ScriptedJoints device(chain.dof());
  ArmConfig config;
  config.reading_timeout_ticks = 5;
  Arm arm(device, chain, config);
  std::vector<double> goal(chain.dof(), 0.3);
  const CommandState& c = arm.move_joints(goal, milliseconds(500));
  for (int i = 0; i < 10; ++i) arm.sense(), arm.actuate();
  ASSERT_TRUE(c.running());
  device.q[2] = kNaN;  // the elbow
  for (int i = 0; i < 5; ++i) arm.sense(), arm.actuate();
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.reason, "no reading from joint elbow");
  for (double q : arm.positions()) EXPECT_TRUE(std::isfinite(q));
  for (double t : device.target) EXPECT_TRUE(std::isfinite(t)) << "the commanded targets too";
  EXPECT_FALSE(arm.sensing());
}

}  // namespace
}  // namespace osm::hal
