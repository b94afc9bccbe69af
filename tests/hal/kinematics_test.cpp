// hal/kinematics: the Trisk model's chains, forward kinematics, and inverse kinematics reaching
// every point of the table's workspace within 5 mm with the hand pointing down.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/arm.hpp"
#include "hal/kinematics.hpp"

namespace osm::hal {
namespace {

const std::string kModel = std::string(OSM_SOURCE_DIR) + "/sim/models/trisk.urdf";

TEST(Kinematics, ArmChainHasSixJointsAndForwardKinematicsAtZero) {
  const RobotModel model = RobotModel::load(kModel);
  const Chain arm = model.chain("torso", "tool");
  ASSERT_EQ(arm.dof(), 6u);
  EXPECT_EQ(arm.movable_names(),
            (std::vector<std::string>{"shoulder_yaw", "shoulder_pitch", "elbow", "wrist_roll",
                                      "wrist_pitch", "tool_roll"}));
  const std::vector<double> zero(6, 0.0);
  const Pose tip = arm.forward(zero);
  // Straight forward: 0.45 + 0.40 + 0.15 along x at shoulder height, approach axis along x.
  EXPECT_NEAR(tip.translation().x(), 1.0, 1e-9);
  EXPECT_NEAR(tip.translation().z(), 0.30, 1e-9);
  EXPECT_NEAR((tip.linear() * Eigen::Vector3d::UnitZ()).x(), 1.0, 1e-9);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const Chain arm = RobotModel::load(kModel).chain("torso", "tool");
  const std::vector<double> q = {0.3, -0.4, 1.1, 0.2, 0.7, -0.5};
  const auto jac = arm.jacobian(q);
  for (std::size_t i = 0; i < 6; ++i) {
    std::vector<double> dq = q;
    dq[i] += 1e-6;
    const Eigen::Vector3d v = (arm.forward(dq).translation() - arm.forward(q).translation()) / 1e-6;
    EXPECT_NEAR((jac.block<3, 1>(0, static_cast<Eigen::Index>(i)) - v).norm(), 0.0, 1e-4) << i;
  }
}

// The torque that holds the arm still is the gradient of its potential energy: each body's mass
// times g times the height of its centre of mass.
TEST(Kinematics, HoldingTorqueIsTheGradientOfThePotentialEnergy) {
  const Chain arm = RobotModel::load(kModel).chain("torso", "tool");
  const auto potential = [&](const std::vector<double>& q) {
    const std::vector<Pose> frames = arm.frames(q);
    double v = 0;
    for (std::size_t d = 0; d < frames.size(); ++d) {
      const ChainJoint& body = arm.joints()[d];
      v += body.mass * 9.81 * (frames[d] * body.com).z();
    }
    return v;
  };
  const std::vector<double> q = {0.3, -0.4, 1.1, 0.2, 0.7, -0.5};
  const ChainVector tau = arm.joint_torques(q);
  ASSERT_EQ(tau.size(), 6);
  EXPECT_GT(tau.norm(), 1.0);  // the arm does weigh something
  for (std::size_t i = 0; i < 6; ++i) {
    std::vector<double> up = q, down = q;
    up[i] += 1e-6;
    down[i] -= 1e-6;
    const double gradient = (potential(up) - potential(down)) / 2e-6;
    EXPECT_NEAR(tau[static_cast<Eigen::Index>(i)], gradient, 1e-4) << arm.movable_names()[i];
  }
}

TEST(Kinematics, InverseReachesTheWholeTableWorkspaceWithinFiveMillimetres) {
  const Chain arm = RobotModel::load(kModel).chain("torso", "tool");
  const std::vector<double> seed = {0.0, 0.5, 1.5, 0.0, 1.0, 0.0};
  int points = 0;
  double worst = 0;
  for (double x = 0.30; x <= 0.701; x += 0.05) {
    for (double y = -0.30; y <= 0.301; y += 0.05) {
      for (double z : {0.03, 0.10, 0.20}) {
        // Approach axis (tool z) straight down, tool x pointing away from the robot.
        const Pose down = from_above({x, y, z});
        const IkResult r = arm.inverse(down, seed);
        const Pose reached = arm.forward(r.q);
        const double err = (reached.translation() - down.translation()).norm();
        worst = std::max(worst, err);
        EXPECT_LT(err, 0.005) << "(" << x << ", " << y << ", " << z << ")";
        EXPECT_LT(r.orientation_error, 0.01) << "(" << x << ", " << y << ", " << z << ")";
        ++points;
      }
    }
  }
  EXPECT_EQ(points, 9 * 13 * 3);
  RecordProperty("worst_position_error_m", std::to_string(worst));
}

TEST(Kinematics, JointLimitsHoldInEverySolution) {
  const Chain arm = RobotModel::load(kModel).chain("torso", "tool");
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // out of reach: best effort, in limits
  const IkResult r = arm.inverse(far, std::vector<double>(6, 0.0));
  EXPECT_FALSE(r.converged);
  const std::vector<double> clamped = arm.clamp(r.q);
  EXPECT_EQ(clamped, r.q);
}

TEST(Kinematics, BadModelsAreRefusedNamingTheFile) {
  try {
    RobotModel::load("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/robot.urdf: cannot read the robot model: No such file or directory");
  }
  const RobotModel model = RobotModel::load(kModel);
  try {
    model.chain("torso", "elbow_link");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), kModel + ": no link 'elbow_link'");
  }
}

}  // namespace
}  // namespace osm::hal
