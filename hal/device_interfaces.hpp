// thesis §4.4: the hardware interface modules, as interfaces a real robot driver implements and
// the simulator implements too. They are deliberately low-level — joint positions in, joint
// targets and effort caps out, fingertip wrenches, camera frames, speech text — because the
// host-side logic (inverse kinematics, trajectories, grip control) is built once on top of them
// (arm.hpp, hand.hpp) and runs the same against either.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "hal/sensor_readings.hpp"

namespace osm::hal {

// A set of position-controlled joints with torque sensing (the arm's control process, §4.4.1;
// the hand and neck motors, §4.4.2–4.4.3).
class JointDevice {
 public:
  virtual ~JointDevice() = default;
  virtual std::size_t size() const = 0;
  // Positions (rad), velocities (rad/s) and the torque each joint spends (N·m).
  virtual void read(std::span<double> q, std::span<double> qd, std::span<double> tau) const = 0;
  // Targets (rad) and, per joint, the most torque it may use to reach them.
  virtual void command(std::span<const double> target, std::span<const double> max_effort) = 0;
  // Where the running move ends (`goal`, rad) and in how long, after each command — for a
  // device that passes the motion on to a controller of its own (a ROS joint trajectory); none
  // running: `goal` empty. The targets above are all a device must follow.
  virtual void heading(std::span<const double> goal, SimTime in) {
    (void)goal;
    (void)in;
  }
};

class TouchDevice {
 public:
  virtual ~TouchDevice() = default;
  virtual FingertipReading fingertip(int finger) const = 0;  // 0, 1, 2
};

class CameraDevice {
 public:
  virtual ~CameraDevice() = default;
  virtual Intrinsics intrinsics() const = 0;
  // The newest frame, if one has been taken since `after` (frames come at the camera's rate);
  // valid until the next sense.
  virtual const Frame* frame(Tick after) const = 0;
};

// Text in and out (§4.5.5; audio comes with the speech backend).
class SpeechDevice {
 public:
  virtual ~SpeechDevice() = default;
  virtual std::vector<std::string> heard() = 0;  // utterances since the last call
  virtual void say(const std::string& text) = 0;
};

}  // namespace osm::hal
