// Thesis §3 (the belief context's object schemas), as ROS shows them: one object schema as a
// visualization_msgs cube at its believed location, of its seen size and turn, in its colour
// category's colour, with a text marker of its categories above it — in a bag (bag.hpp) and
// live (bridge.hpp's BeliefPublisher). Plain C++17, for the bridge too.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>

namespace osm::hal::ros {

struct SchemaMarker {
  int id = 0;                                    // the schema's
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  // its location, in the topics' frame (torso)
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);  // m
  double yaw = 0;                                          // about the vertical (rad)
  std::array<float, 3> rgb{0.6F, 0.6F, 0.6F};              // its colour category's, 0…1
  std::string label;                                       // "#9 red block large"
};

}  // namespace osm::hal::ros
