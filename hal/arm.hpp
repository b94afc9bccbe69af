// thesis §4.4.1: the arm's host process — it takes Cartesian targets (a position and a rotation
// matrix for the tool) or joint targets, solves the inverse kinematics, and feeds the joints a
// smooth trajectory (a cosine-profiled joint-space path, one point per tick); it also reports
// the joint state, the forward kinematics and the torque each joint would need to hold still
// against gravity, so that a residual shows an unexpected load (a collision, §4.7.1).
//
// A command fails at once if the target is out of reach, fails if the joints have not arrived
// `settle_time` after the trajectory ends (something is in the way), and fails if a joint's
// reading is not a number for `reading_timeout_ticks` (joint_reading.hpp; the arm then holds).
#pragma once
#include <span>
#include <vector>

#include "hal/command.hpp"
#include "hal/device_interfaces.hpp"
#include "hal/joint_reading.hpp"
#include "hal/kinematics.hpp"

namespace osm::hal {

// The tool posed for a grasp or a tap from above at `at`: the approach axis (tool z) straight
// down, the tool's x axis pointing away from the robot.
Pose from_above(const Eigen::Vector3d& at);
// The same with the tool's x axis (the fingers' closing direction) at `yaw` about the vertical.
Pose from_above(const Eigen::Vector3d& at, double yaw);

struct ArmConfig {
  SimTime tick = milliseconds(10);
  SimTime settle_time = milliseconds(1000);
  double arrival_tolerance = 0.02;  // rad
  int reading_timeout_ticks = 10;   // a joint reading NaN this long fails the running command
};

class Arm {
 public:
  Arm(JointDevice& joints, Chain chain, ArmConfig config = {});

  // The tick's two halves (called by the Body).
  void sense();
  void actuate();

  const std::vector<double>& positions() const { return q_; }
  // Whether every joint read a number this tick (else positions() keeps its last good values).
  bool sensing() const { return reading_.complete() && reading_.all_good(); }
  const std::vector<double>& velocities() const { return qd_; }
  const std::vector<double>& torques() const { return tau_; }
  // Measured minus expected torque per joint: the expectation is what the model needs for the
  // trajectory's commanded acceleration against gravity, so a residual means an external load.
  ChainVector torque_residuals() const;  // allocates nothing
  Pose tool_pose() const { return chain_.forward(q_); }
  std::vector<Pose> frames() const { return chain_.frames(q_); }
  const Chain& chain() const { return chain_; }

  // Moves take `duration`, or longer where a joint would pass 90 % of its velocity limit.
  const CommandState& move_to(const Pose& target, SimTime duration);
  const CommandState& move_joints(std::vector<double> target, SimTime duration);
  // Hold the current position; a running command fails with `reason`.
  void stop(const std::string& reason = "stopped");
  const CommandState& command() const { return state_; }
  // What the last actuate() sent the joints (none before the first full reading: empty).
  std::span<const double> targets() const {
    return holding_ ? std::span<const double>(target_) : std::span<const double>();
  }
  std::span<const double> efforts() const {
    return holding_ ? std::span<const double>(effort_) : std::span<const double>();
  }

 private:
  JointDevice& joints_;
  Chain chain_;
  ArmConfig config_;
  std::vector<double> q_, qd_, tau_;
  std::vector<double> from_, to_, target_, effort_, accel_;
  std::vector<bool> continuous_;    // per movable joint
  std::vector<std::string> names_;  // per movable joint
  JointReading reading_;
  bool holding_ = false;  // commanding, from the first full reading on
  long step_ = 0, steps_ = 0, overtime_ = 0;
  CommandState state_;
};

}  // namespace osm::hal
