// One transform between two of the robot's links (hal/link_tree.hpp poses them all; the ROS
// bridge sends them on /tf, the fixed ones on /tf_static). Plain C++17, for the bridge too.
#pragma once
#include <Eigen/Geometry>
#include <string>

namespace osm::hal {

// The frame the camera's images are in (optical axes), a child of the URDF's "camera" link.
inline const char* const kCameraOpticalFrame = "camera_optical";

struct LinkTransform {
  std::string parent, child;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the child's frame in the parent's
  bool fixed = false;  // by a fixed joint: the same always (ROS sends it once, on /tf_static)
};

}  // namespace osm::hal
