// One transform between two of the robot's links (hal/link_tree.hpp poses them all; the ROS
// bridge sends them on /tf). Plain C++17, for the bridge too.
#pragma once
#include <Eigen/Geometry>
#include <string>

namespace osm::hal {

// The frame the camera's images are in (optical axes), a child of the URDF's "camera" link.
inline const char* const kCameraOpticalFrame = "camera_optical";

struct LinkTransform {
  std::string parent, child;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the child's frame in the parent's
};

}  // namespace osm::hal
