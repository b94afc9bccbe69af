// Thesis §4.2 (the robot's body as its model describes it): every link of the robot's URDF posed
// from the joint readings — one transform per URDF joint, from its parent link to its child, as
// a robot_state_publisher gives ROS's /tf — with the camera's optical frame (z forward, x right,
// y down; hal/camera_geometry.hpp) as a child of the camera link, the frame its images and
// CameraInfo name. A joint driven by none of the devices follows the joint it mimics, or stays
// at zero.
#pragma once
#include <string>
#include <vector>

#include "hal/kinematics.hpp"
#include "hal/link_transform.hpp"
#include "hal/snapshot.hpp"

namespace osm::hal {

class LinkTree {
 public:
  // ModelError if the model has no "camera" link.
  LinkTree(const RobotModel& model, const JointNames& devices);
  // Every transform for the snapshot's joint positions (a reading that is not a number: zero).
  // Allocates nothing after the first call.
  const std::vector<LinkTransform>& pose(const SensorSnapshot& s);
  const std::vector<LinkTransform>& transforms() const { return out_; }

 private:
  struct Joint {
    Pose origin = Pose::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    enum class Kind { Fixed, Turning, Sliding } kind = Kind::Fixed;
    int device = -1, index = -1;  // the arm (0), hand (1) or neck (2) joint it reads
    int mimics = -1;              // else the joint (in joints_) it follows
    double multiplier = 1, offset = 0;
  };
  double angle(const Joint& j, const SensorSnapshot& s) const;

  std::vector<Joint> joints_;
  std::vector<LinkTransform> out_;  // in joints_' order, the optical frame last
};

}  // namespace osm::hal
