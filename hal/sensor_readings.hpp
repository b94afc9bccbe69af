// thesis §4.4–4.5: what the hardware interface modules report — a fingertip's contact, a camera
// frame, the camera's intrinsics. Plain data, C++17, so the ROS bridge (hal/ros) can use it too.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/base/time.hpp"

namespace osm::hal {

// One fingertip's six-axis force-torque reading, reduced to contact (§4.5.1): where the contact
// is and the force on the finger, in the robot's frame.
struct FingertipReading {
  bool contact = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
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

}  // namespace osm::hal
