// Thesis §4.2–4.3, Trisk's hardware modules on networked computers: the names of the
// ROS topics the HAL runs over, read from one file (hal/ros/topics.yaml). C++17, for the bridge.
#pragma once
#include <array>
#include <stdexcept>
#include <string>

#include "engine/base/errors.hpp"

namespace osm::hal::ros {

// What is wrong with the ROS graph or its configuration: no master, a missing or malformed
// topics file (named with its line and field), the other end not answering in time.
class RosError : public osm::RuntimeError {
 public:
  using osm::RuntimeError::RuntimeError;
};

struct JointTopics {
  std::string state, command;
};
struct FingertipTopics {
  std::string wrench, contact;
};

struct RosTopics {
  std::string frame;  // of the fingertips' wrenches and contact points
  JointTopics arm, hand, neck;
  std::string image, camera_info;
  std::array<FingertipTopics, 3> fingertips;
  std::string heard, said;
  std::string sensed, commanded;  // lockstep
  std::string control, world;     // the scenario harness
};

// The topics file; RosError naming the file, the line and the field that is missing or not a
// topic name.
RosTopics load_topics(const std::string& path);

}  // namespace osm::hal::ros
