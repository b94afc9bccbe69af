// thesis §4.4: one cycle's readings of the Trisk's devices and the commands a tick makes for
// them, as plain data: what an embedding controller fills and sends (snapshot_body.hpp), and
// what the ROS bridge carries between processes (hal/ros). C++17, so the bridge can use it.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "hal/sensor_readings.hpp"

namespace osm::hal {

// The URDF joints of each joint device, in the device's order: the arm's chain from the torso
// to the tool, the three fingers and the spread, the neck's pan and tilt (joint_names(),
// trisk_body.hpp).
struct JointNames {
  std::vector<std::string> arm, hand, neck;
};

struct JointState {
  std::vector<double> q, qd, tau;  // rad, rad/s, N·m; in joint_names() order
};
// Empty until the device's joints have all been read once (there is no position to hold before).
struct JointCommand {
  std::vector<double> target, max_effort;  // rad, N·m
  // Where the running move ends and in how long (JointDevice::heading); none: `goal` empty.
  std::vector<double> goal;
  SimTime goal_in = 0;
};

struct SensorSnapshot {
  JointState arm, hand, neck;
  std::array<FingertipReading, 3> fingertips{};
  // The newest camera frame; it is new to the engine when its `taken` tick is later than the
  // last one fed (-1: none yet).
  Frame frame;
  std::vector<std::string> heard;  // what the person said since the last snapshot
};

struct Commands {
  JointCommand arm, hand, neck;
  std::vector<std::string> said;  // what the robot said this tick
};

}  // namespace osm::hal
