// thesis §4.4: the Trisk body over any devices — the hardware interface modules
// (device_interfaces.hpp), given by whoever drives the robot, and the host processes the behaviors
// use over them: the arm's and the neck's trajectories and kinematics (arm.hpp) and the hand's grip
// control (hand.hpp). The simulator builds one over its simulated devices (sim/trisk.hpp); a robot
// controller builds one over its own drivers, or over buffers it fills each tick
// (snapshot_body.hpp).
#pragma once
#include <string>
#include <vector>

#include "engine/base/time.hpp"
#include "engine/core/body.hpp"
#include "hal/arm.hpp"
#include "hal/device_interfaces.hpp"
#include "hal/hand.hpp"
#include "hal/kinematics.hpp"
#include "hal/robot.hpp"
#include "hal/snapshot.hpp"

namespace osm::hal {

// The robot's devices. Each joint device reports and takes its joints in the order
// joint_names() gives.
struct TriskDevices {
  JointDevice& arm;
  JointDevice& hand;
  JointDevice& neck;
  TouchDevice& touch;
  CameraDevice& camera;
  SpeechDevice& speech;
};

// The URDF joints of each joint device, in the device's order (JointNames, snapshot.hpp).
JointNames joint_names(const RobotModel& model);

class TriskBody : public Body {
 public:
  // The model and the devices must outlive the body; `tick` is the engine's tick period.
  TriskBody(const RobotModel& model, TriskDevices devices, SimTime tick = milliseconds(10));

  void sense(Tick now) override;    // the host processes read their joints and fingertips
  void actuate(Tick now) override;  // and send this tick's joint targets and effort caps

  Arm& arm() { return arm_; }
  Hand& hand() { return hand_; }
  Arm& neck() { return neck_; }
  // What the behaviors get (behaviors/trisk.hpp).
  Robot robot() {
    return {arm_, hand_, neck_, devices_.camera, devices_.touch, devices_.speech, model_};
  }

 private:
  const RobotModel& model_;
  TriskDevices devices_;
  Arm arm_;
  Hand hand_;
  Arm neck_;
};

}  // namespace osm::hal
