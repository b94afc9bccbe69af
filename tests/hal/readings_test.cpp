// The host processes' guard against faulty readings — a joint reading NaN keeps its
// last good value and, kept up, fails the arm's motion naming the joint; a fingertip force spike
// moves the hand's grip effort by no more than the force wanted; a grip that has built up clamps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hal/arm.hpp"
#include "hal/hand.hpp"
#include "hal/joint_reading.hpp"

namespace osm::hal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Joints that report what the test sets and remember the last command.
struct ScriptedJoints : JointDevice {
  std::vector<double> q, target, effort;
  explicit ScriptedJoints(std::size_t n) : q(n, 0.1), target(n, 0), effort(n, 0) {}
  std::size_t size() const override { return q.size(); }
  void read(std::span<double> pq, std::span<double> pqd, std::span<double> ptau) const override {
    for (std::size_t i = 0; i < q.size(); ++i) pq[i] = q[i], pqd[i] = 0, ptau[i] = 0;
  }
  void command(std::span<const double> t, std::span<const double> e) override {
    target.assign(t.begin(), t.end());
    effort.assign(e.begin(), e.end());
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

// Fingertips that press with the force the test sets.
struct ScriptedTouch : TouchDevice {
  std::array<double, 3> newtons{};
  FingertipReading fingertip(int f) const override {
    const double n = newtons[static_cast<std::size_t>(f)];
    return {n > 0, Eigen::Vector3d(0.45, 0, 0.03), Eigen::Vector3d(n, 0, 0)};
  }
};

// A hand over scripted fingers and fingertips, closing with 4 N per fingertip.
struct HandGrip : ::testing::Test {
  ScriptedJoints fingers{4};
  ScriptedTouch touch;
  const HandConfig config;
  Hand hand{fingers, touch, config};
  void SetUp() override { hand.close(4.0); }
};

// The grip loop's error per tick is bounded by the force wanted: a 30 N spike on a finger that
// should feel 4 N (and feels 3 N: the grip is still building up) lowers its effort by gain × 4,
// not gain × 26.
TEST_F(HandGrip, ASpikeInAFingertipReadingMovesTheEffortNoMoreThanTheForceWanted) {
  touch.newtons = {3.0, 4.0, 8.0};
  for (int i = 0; i < 5; ++i) hand.sense(), hand.actuate();
  const double before = fingers.effort[0];
  touch.newtons[0] = 30.0;
  hand.sense(), hand.actuate();
  EXPECT_NEAR(before - fingers.effort[0], config.gain * 4.0, 1e-12);
  touch.newtons[0] = 3.0;
  hand.sense(), hand.actuate();
  EXPECT_NEAR(before - fingers.effort[0], config.gain * 3.0, 1e-12) << "and goes on from there";
  EXPECT_TRUE(hand.command().running());
}

// Once every finger feels its force, the grip is done and clamped: the fingers held at the angles
// read, able to bear twice the effort that made the grip, and a reading no longer moves them.
TEST_F(HandGrip, AGripThatHasBuiltUpIsDoneAndClampedWhereTheFingersAre) {
  fingers.q = {0.2, 0.25, 0.3, 0.0};
  touch.newtons = {4.0, 4.0, 8.0};
  for (int i = 0; i < config.settle_ticks; ++i) {
    EXPECT_TRUE(hand.command().running());
    hand.sense(), hand.actuate();
  }
  ASSERT_TRUE(hand.command().done());
  const std::vector<double> effort = fingers.effort;
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(fingers.target[i], fingers.q[i]);
  EXPECT_DOUBLE_EQ(effort[2], 2 * effort[0]) << "finger 3 opposes both others";
  EXPECT_NEAR(effort[0], config.clamp_effort * 4.0 * config.lever, 0.05);
  touch.newtons = {1.0, 9.0, 2.0};
  fingers.q = {0.1, 0.1, 0.1, 0.0};
  for (int i = 0; i < 10; ++i) hand.sense(), hand.actuate();
  EXPECT_EQ(fingers.effort, effort);
  EXPECT_DOUBLE_EQ(fingers.target[0], 0.2) << "held where it was clamped";
}

}  // namespace
}  // namespace osm::hal
