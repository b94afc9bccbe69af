// Thesis §4.2–4.4: the HAL backend over ROS 1 — the Trisk body whose devices are
// topics (bridge.hpp): each tick takes the readings from the robot's end, lets the host
// processes run over them (snapshot_body.hpp) and publishes what the tick commanded.
//
//   hal::ros::Graph graph("osm", wait);
//   hal::ros::RobotEnd end(hal::ros::load_topics(file), hal::joint_names(model), tick);
//   hal::ros::RosBody body(model, end, end.camera(wait), hal::ros::Pace::FreeRunning, tick, wait);
//   engine.attach(&body);  // and tick it on the controller's clock
//
// Free-running (a real robot) takes the newest reading of each topic; lockstep (a simulator
// node, sim/ros) waits for the readings of exactly this tick, so a run is reproducible.
#pragma once
#include "engine/core/body.hpp"
#include "hal/kinematics.hpp"
#include "hal/robot.hpp"
#include "hal/ros/bridge.hpp"
#include "hal/snapshot_body.hpp"

namespace osm::hal::ros {

// The joint devices' limits from the robot model (a joint without <limit>: any position, no
// most torque), for the robot's end to check commands against (HardwareEnd).
JointLimits joint_limits(const RobotModel& model);

class RosBody : public Body {
 public:
  // `end` and `model` outlive the body; `wait` bounds each tick's waiting in lockstep.
  RosBody(const RobotModel& model, RobotEnd& end, Intrinsics camera, Pace pace,
          SimTime tick = milliseconds(10), Wait wait = Wait(10'000));

  // RosError if the readings do not come (lockstep) or do not fit the robot.
  void sense(Tick now) override;
  void actuate(Tick now) override;
  Robot robot() { return body_.robot(); }

 private:
  RobotEnd& end_;
  Pace pace_;
  Wait wait_;
  SensorSnapshot snapshot_;
  SnapshotBody body_;
};

}  // namespace osm::hal::ros
