// thesis §4.7.1 "location-based collision detection": the robot's own body, as the boxes of its
// URDF model posed by its joint angles, tested with FCL against the workcell's fixtures (table,
// equipment) and against itself. The always-on collision process reads the joint states each tick,
// sets them here and writes what check() reports to its history.
//
// Pairs checked: every link box against every fixture, and link boxes against each other when the
// links are more than two links apart in the model's tree (neighbours overlap at their joints by
// design) and not both in the hand (fingers meeting each other or the palm is a grasp, not a
// collision). Everything is built once; check() allocates nothing in steady state.
// An action can also pose the volumes where it means to put the arm and ask how much room the
// hand has there from objects it believes stand on the table (hand_clearance).
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/kinematics.hpp"
#include "hal/workcell.hpp"

namespace osm::hal {

// Two volumes closer than the check's margin: the link, what it meets (a fixture or another
// link), the point between them in the robot's frame, and their distance (≤ 0: in contact).
struct VolumeContact {
  const std::string* link;
  const std::string* other;
  bool self = false;  // `other` is a link of the robot
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double distance = 0;
};

// One of the robot's collision boxes, posed by the current angles.
struct PosedBox {
  const std::string* link;
  Eigen::Vector3d size;
  Pose pose;
};

// An object believed to stand on the table, as a volume to keep clear of: a box of `size`, or
// (`round`) an upright cylinder `size.x()` across and `size.z()` high; `pose` its centre.
struct Obstacle {
  Pose pose = Pose::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  bool round = false;
};

class CollisionVolumes {
 public:
  CollisionVolumes(const RobotModel& model, std::vector<Fixture> fixtures = trisk_workcell());
  ~CollisionVolumes();
  CollisionVolumes(CollisionVolumes&&) noexcept;
  CollisionVolumes& operator=(CollisionVolumes&&) noexcept;

  // The indices of named joints, for set_angles (a ModelError for an unknown name).
  std::vector<int> joint_indices(std::span<const std::string> names) const;
  // Sets joint angles and poses the volumes; mimic joints follow their leader.
  void set_angles(std::span<const int> joints, std::span<const double> q);
  // The pairs closer than `margin` (m) at the current angles,
  // in a fixed order (self pairs, then fixtures, each in model order). Valid until the next call.
  std::span<const VolumeContact> check(double margin = 0.0);

  // The least distance from the hand's volumes (palm and fingers) at the current angles to the
  // obstacles; negative where one overlaps; +infinity without obstacles.
  double hand_clearance(std::span<const Obstacle> obstacles) const;

  std::size_t pair_count() const;
  // The robot's boxes at the current angles (for projecting the body into the image).
  std::span<const PosedBox> boxes() const;
  // A link's pose from the current angles (for tests and the body schemas' projections).
  Pose link_pose(const std::string& link) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace osm::hal
