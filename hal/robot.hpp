// thesis §4.4: the robot as the behaviors reach it — the host processes over the arm, the hand
// and the neck, the camera, the fingertips, speech, and the robot's model. A real robot's
// driver builds this from its devices; the simulated Trisk builds it from its own.
#pragma once
#include <array>

#include "hal/arm.hpp"
#include "hal/device_interfaces.hpp"
#include "hal/hand.hpp"
#include "hal/kinematics.hpp"

namespace osm::hal {

// Named neck poses (thesis §4.4.3, §4.7.3): pan, tilt.
inline constexpr std::array<double, 2> kLookAtTable = {0.0, 0.95};
inline constexpr std::array<double, 2> kLookAtPerson = {0.0, -0.1};
// The arm at rest: turned to the robot's right and folded up, out of the camera's view of the
// table.
inline constexpr std::array<double, 6> kArmHome = {-1.57, -0.6, 1.6, 0.0, 0.0, 0.0};

struct Robot {
  Arm& arm;
  Hand& hand;
  Arm& neck;  // its tool frame is the camera
  CameraDevice& camera;
  TouchDevice& touch;
  SpeechDevice& speech;
  const RobotModel& model;
};

}  // namespace osm::hal
