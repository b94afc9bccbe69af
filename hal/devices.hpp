// thesis §4.4: the hardware interface modules, as interfaces a real robot driver implements and
// the simulator implements too. They are deliberately low-level — joint positions in, joint
// targets and effort caps out, fingertip wrenches, camera frames, speech text — because the
// host-side logic (inverse kinematics, trajectories, grip control) is built once on top of them
// (arm.hpp, hand.hpp) and runs the same against either.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/time.hpp"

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
};

// One fingertip's six-axis force-torque reading, reduced to contact (§4.5.1): where the contact
// is and the force on the finger, in the robot's frame.
struct FingertipReading {
  bool contact = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

class TouchDevice {
 public:
  virtual ~TouchDevice() = default;
  virtual FingertipReading fingertip(int finger) const = 0;  // 0, 1, 2
};

// An RGB frame, row-major, 3 bytes a pixel, with the tick it was taken at.
struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Tick taken = -1;
};

// The pinhole model with radial lens distortion (k1, k2 on the normalised image radius²); see
// camera_geometry.hpp for projecting and for correcting the distortion.
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  double k1 = 0, k2 = 0;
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
