// The simulated Trisk through the HAL, ticked by the engine: the arm's host process reaches
// targets and reports failure, the hand holds a commanded grip force, and the torque residual
// detects a collision at once with no false alarm over 100 s of free motion.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/engine.hpp"
#include "scripted.hpp"
#include "sim/trisk.hpp"

namespace osm {
namespace {

using test::Scripted;

struct Body : ::testing::Test {
  hal::RobotModel model = hal::RobotModel::load(test::model_path());
  sim::SimulatedTrisk trisk{model};
  Engine engine;
  void SetUp() override { engine.attach(&trisk); }

  // Ticks until the command is no longer running (at most `limit` ticks).
  int wait(const hal::CommandState& (hal::Arm::*)() const, int limit = 600) {
    int n = 0;
    while (trisk.arm().command().running() && n < limit) engine.tick(), ++n;
    return n;
  }
  int wait_hand(int limit = 600) {
    int n = 0;
    while (trisk.hand().command().running() && n < limit) engine.tick(), ++n;
    return n;
  }
  void run(int ticks) {
    for (int i = 0; i < ticks; ++i) engine.tick();
  }
};

TEST_F(Body, ArmReachesACartesianTargetAndSaysSo) {
  engine.tick();
  const hal::Pose target = Scripted::down_at(0.45, 0.10, 0.15);
  trisk.arm().move_to(target, milliseconds(1500));
  wait(&hal::Arm::command);
  EXPECT_TRUE(trisk.arm().command().done()) << trisk.arm().command().reason;
  EXPECT_LT((trisk.scene().link_pose("tool").translation() - target.translation()).norm(), 0.005);
  EXPECT_LT((trisk.arm().tool_pose().translation() - target.translation()).norm(), 0.005)
      << "forward kinematics of the sensed joints agrees with the world";
  const hal::CommandState& far = trisk.arm().move_to(Scripted::down_at(2.0, 0.0, 0.1), seconds(1));
  EXPECT_TRUE(far.failed());
  EXPECT_EQ(far.reason.rfind("out of reach", 0), 0u) << far.reason;
}

// The wrist roll is continuous and its sensed angle wraps at ±π: a move from just below π to
// just past it goes the short way (not a turn of the whole wrist round, with whatever the hand
// holds) and is reported arrived.
TEST_F(Body, AContinuousJointCrossingPiGoesTheShortWayAndArrives) {
  engine.tick();
  std::vector<double> q = trisk.arm().positions();
  constexpr std::size_t kWristRoll = 3;
  q[kWristRoll] = M_PI - 0.1;
  trisk.arm().move_joints(q, milliseconds(1500));
  wait(&hal::Arm::command);
  ASSERT_TRUE(trisk.arm().command().done()) << trisk.arm().command().reason;
  q[kWristRoll] = M_PI + 0.1;
  trisk.arm().move_joints(q, milliseconds(500));
  double nearest_zero = M_PI;
  int n = 0;
  while (trisk.arm().command().running() && n < 600) {
    engine.tick(), ++n;
    nearest_zero = std::min(nearest_zero, std::abs(trisk.arm().positions()[kWristRoll]));
  }
  EXPECT_TRUE(trisk.arm().command().done()) << trisk.arm().command().reason;
  EXPECT_GT(nearest_zero, 2.8) << "the wrist turned the long way round";
  EXPECT_LT(n, 150) << "ticks to arrive";
}

TEST_F(Body, FingertipForcesReadWithinFivePercentOfTheCommandedGrip) {
  trisk.scene().add_object({.id = "block",
                            .shape = sim::Shape::Box,
                            .size = {0.05, 0.05, 0.05},
                            .color = "green",
                            .mass = 0.1,
                            .at = {0.45, 0.0}});
  engine.tick();
  trisk.hand().open();
  trisk.arm().move_to(Scripted::down_at(0.45, 0.0, 0.16), milliseconds(1500));
  wait(&hal::Arm::command);
  trisk.arm().move_to(Scripted::down_at(0.45, 0.0, 0.04), milliseconds(1000));
  wait(&hal::Arm::command);
  ASSERT_TRUE(trisk.arm().command().done()) << trisk.arm().command().reason;
  constexpr double kGrip = 4.0;
  trisk.hand().close(kGrip);
  wait_hand();
  ASSERT_TRUE(trisk.hand().command().done()) << trisk.hand().command().reason;
  for (int i = 0; i < 3; ++i) {
    const double want = (i == 2 ? 2 : 1) * kGrip;
    EXPECT_TRUE(trisk.hand().fingertip(i).contact) << "finger " << i;
    EXPECT_NEAR(trisk.hand().fingertip(i).force.norm(), want, 0.05 * want) << "finger " << i;
  }
}

TEST_F(Body, TorqueResidualDetectsACollisionWithinTwoTicksAndNothingElse) {
  constexpr double kThreshold = 15.0;  // N·m: above the model error of free motion
  auto residual = [&] {
    double worst = 0;
    for (double r : trisk.arm().torque_residuals()) worst = std::max(worst, std::abs(r));
    return worst;
  };
  engine.tick();
  // From rest to over the table first, then 100 s of free motion between seeded points over it.
  // (The long swing from the rest pose ends lagging its trajectory and leaves a residual of
  // ~20 N·m at the shoulder for a few ticks: a known limit of the model-based residual.)
  trisk.arm().move_to(Scripted::down_at(0.5, 0.0, 0.2), milliseconds(1500));
  wait(&hal::Arm::command);
  std::uint64_t lcg = 7;
  auto next = [&](double lo, double hi) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(lcg >> 11) / 9007199254740992.0;
  };
  double worst_free = 0;
  const SimTime start = engine.sim_time();
  while (engine.sim_time() - start < seconds(100)) {
    trisk.arm().move_to(Scripted::down_at(next(0.3, 0.7), next(-0.3, 0.3), next(0.05, 0.25)),
                        milliseconds(1500));
    for (int i = 0; i < 200 && trisk.arm().command().running(); ++i) {
      engine.tick();
      worst_free = std::max(worst_free, residual());
    }
  }
  EXPECT_LT(worst_free, kThreshold) << "no false detection over 100 s of free motion";
  RecordProperty("worst_free_residual", std::to_string(worst_free));

  // A heavy crate in the way of a sweep across the table.
  trisk.arm().move_to(Scripted::down_at(0.5, -0.3, 0.10), milliseconds(1500));
  wait(&hal::Arm::command);
  trisk.scene().add_object({.id = "crate",
                            .shape = sim::Shape::Box,
                            .size = {0.3, 0.1, 0.4},
                            .color = "gray",
                            .mass = 40,
                            .friction = 1.0,
                            .at = {0.5, 0.0}});
  run(20);
  trisk.arm().move_to(Scripted::down_at(0.5, 0.3, 0.10), milliseconds(2000));
  Tick touched = -1, detected = -1;
  for (int i = 0; i < 300 && detected < 0; ++i) {
    engine.tick();
    if (touched < 0 && !trisk.scene().robot_contacts().empty()) touched = engine.now();
    if (residual() > kThreshold) detected = engine.now();
  }
  ASSERT_GE(touched, 0) << "the arm reached the crate";
  ASSERT_GE(detected, 0) << "the residual saw it";
  EXPECT_LE(detected - touched, 2);
  EXPECT_GE(detected, touched);
}

}  // namespace
}  // namespace osm
